# The Python module ehsa_phm under pytest (test_module.py).
if(NOT TARGET ehsa_phm_python OR NOT EHSA_HAVE_PYTEST OR NOT TARGET ehsa-campaign)
  return()
endif()
ehsa_add_pytest(python.ehsa_phm test_module.py LABELS python e2e ENVIRONMENT
  "PYTHONPATH=${EHSA_PYTHON_MODULE_DIR}" "EHSA_SOURCE=${PROJECT_SOURCE_DIR}"
  "EHSA_CAMPAIGN=$<TARGET_FILE:ehsa-campaign>")
# The ProgPy head-to-head script (ProgPy optional) and its C++ driver.
if(TARGET ehsa-pf-h2h)
  ehsa_add_pytest(python.head_to_head test_head_to_head.py LABELS python ENVIRONMENT
    "EHSA_SOURCE=${PROJECT_SOURCE_DIR}" "EHSA_PF_H2H=$<TARGET_FILE:ehsa-pf-h2h>")
endif()
