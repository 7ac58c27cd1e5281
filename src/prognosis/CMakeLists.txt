# ehsa::prognosis (in ehsa_core): SIR particle filter, degradation model, hazard zone, RUL.
target_sources(ehsa_core PRIVATE
  resampling.cpp
  hazard_zone.cpp
  growth_model.cpp
  rul_summary.cpp
  ziggurat.cpp)
