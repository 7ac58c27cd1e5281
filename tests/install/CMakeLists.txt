# Installs this build into a scratch prefix, then configures, builds and runs a separate
# consumer project that does find_package(ehsa_phm CONFIG REQUIRED), links every exported
# library (ehsa::core, ehsa::eval, ehsa::plant, ehsa::sim) and calls compiled code of each.
# Proves the exported package works from outside the source tree.
if(NOT EHSA_INSTALL)
  return()
endif()
# A sanitizer build installs instrumented static libraries: the consumer must link the same
# sanitizer runtimes (as a rig project built against them would).
set(_consumer_flags "")
if(EHSA_SANITIZE)
  list(JOIN EHSA_SANITIZE "," _consumer_san)
  set(_consumer_flags "-fsanitize=${_consumer_san}")
endif()
add_test(NAME install.ConsumerProjectFindsAndLinksCore
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
    -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER}
    "-DCONSUMER_FLAGS=${_consumer_flags}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.ConsumerProjectFindsAndLinksCore PROPERTIES
  LABELS install TIMEOUT 300 PASS_REGULAR_EXPRESSION "consumer: ok")
