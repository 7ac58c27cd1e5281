target_sources(ehsa_core PRIVATE phm_engine.cpp ehsa_engine_c.cpp)
