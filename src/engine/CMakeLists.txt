target_sources(ehsa_core PRIVATE frame_screen.cpp segmenter.cpp fault_chain.cpp phm_engine.cpp
                                 ehsa_engine_c.cpp)
