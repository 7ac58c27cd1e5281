target_sources(ehsa_core PRIVATE low_pass.cpp derivative.cpp running_stats.cpp signal.cpp)
