ehsa_add_gtest(test_hil_pacer SOURCES test_pacer.cpp LIBS ehsa::hil LABELS hil)
ehsa_add_gtest(test_hil_loop_stats SOURCES test_loop_stats.cpp LIBS ehsa::hil LABELS hil)
ehsa_add_gtest(test_hil_udp_socket SOURCES test_udp_socket.cpp LIBS ehsa::hil LABELS hil)

if(NOT TARGET ehsa-hil)
  return()
endif()
# Two ehsa-hil processes against each other on 127.0.0.1 (driver: see its header comment).
add_executable(hil_loopback_driver hil_loopback_driver.cpp)
ehsa_target_defaults(hil_loopback_driver)
add_test(NAME hil.LoopbackRigAndExternalReproduceTheLocalReportsBitExactly
         COMMAND hil_loopback_driver $<TARGET_FILE:ehsa-hil> clean)
add_test(NAME hil.InjectedFaultsAreCountedAndDroppedAndReportsStayTheSame
         COMMAND hil_loopback_driver $<TARGET_FILE:ehsa-hil> inject)
set_tests_properties(hil.LoopbackRigAndExternalReproduceTheLocalReportsBitExactly
                     hil.InjectedFaultsAreCountedAndDroppedAndReportsStayTheSame
                     PROPERTIES LABELS "hil;e2e" TIMEOUT 150 RUN_SERIAL ON)
