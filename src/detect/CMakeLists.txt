target_sources(ehsa_core PRIVATE statistics.cpp detector.cpp isolation.cpp)
