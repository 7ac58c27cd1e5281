target_sources(ehsa_core PRIVATE phm_engine.cpp)
