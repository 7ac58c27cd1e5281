target_sources(ehsa_core PRIVATE pressure_gain.cpp window_extractors.cpp filter_resistance.cpp)
