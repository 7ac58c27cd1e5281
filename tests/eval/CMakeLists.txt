ehsa_add_gtest(test_eval_prognostic_metrics SOURCES test_prognostic_metrics.cpp
  LIBS ehsa::eval LABELS eval)
ehsa_add_gtest(test_eval_detection_metrics SOURCES test_detection_metrics.cpp
  LIBS ehsa::eval LABELS eval)
