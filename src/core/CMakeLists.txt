target_sources(ehsa_core PRIVATE core.cpp)
