ehsa_add_gtest(test_link_crc32 SOURCES test_crc32.cpp LIBS ehsa::core LABELS core link)
ehsa_add_gtest(test_link_frames SOURCES test_frames.cpp
  LIBS ehsa::core ehsa_test_alloc_counter LABELS core link)
ehsa_add_gtest(test_link_sequencer SOURCES test_sequencer.cpp LIBS ehsa::core LABELS core link)
