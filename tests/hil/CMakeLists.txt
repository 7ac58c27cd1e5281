ehsa_add_gtest(test_hil_pacer SOURCES test_pacer.cpp LIBS ehsa::hil LABELS hil)
ehsa_add_gtest(test_hil_loop_stats SOURCES test_loop_stats.cpp
  LIBS ehsa::hil ehsa_test_alloc_counter LABELS hil)
ehsa_add_gtest(test_hil_udp_socket SOURCES test_udp_socket.cpp LIBS ehsa::hil LABELS hil)
if(TARGET ehsa_plant AND TARGET ehsa_sim)
  ehsa_add_gtest(test_hil_life SOURCES test_life.cpp LIBS ehsa::hil LABELS hil)
  ehsa_add_gtest(test_hil_loop SOURCES test_loop.cpp LIBS ehsa::hil LABELS hil)
endif()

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
add_test(NAME hil.GarbageFloodAtOneKilohertzIsDroppedAndEveryGoodFrameAnswered
         COMMAND hil_loopback_driver $<TARGET_FILE:ehsa-hil> realtime-flood)
set_tests_properties(hil.LoopbackRigAndExternalReproduceTheLocalReportsBitExactly
                     hil.InjectedFaultsAreCountedAndDroppedAndReportsStayTheSame
                     hil.GarbageFloodAtOneKilohertzIsDroppedAndEveryGoodFrameAnswered
                     PROPERTIES LABELS "hil;e2e" TIMEOUT 150 RUN_SERIAL ON)

# End-to-end: exit codes and messages of ehsa-hil (2 usage/config, 4 I/O), and the default run.
function(ehsa_hil_e2e name code)
  cmake_parse_arguments(ARG "" "STDERR;STDOUT" "ARGS" ${ARGN})
  list(JOIN ARG_ARGS "|" _args)
  # An expected failure must be a clear message, never the app's "internal error" path.
  set(_defs -DEXE=$<TARGET_FILE:ehsa-hil> "-DARGS=${_args}" -DEXPECT_CODE=${code}
            "-DFORBID_STDERR=internal error")
  if(ARG_STDERR)
    list(APPEND _defs "-DEXPECT_STDERR=${ARG_STDERR}")
  endif()
  if(ARG_STDOUT)
    list(APPEND _defs "-DEXPECT_STDOUT=${ARG_STDOUT}")
  endif()
  add_test(NAME ehsa_hil_e2e.${name}
           COMMAND ${CMAKE_COMMAND} ${_defs} -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
  set_tests_properties(ehsa_hil_e2e.${name} PROPERTIES LABELS "hil;e2e" TIMEOUT 150)
endfunction()

# Healthy plant frames of a whole life trip none of the engine's input checks.
ehsa_hil_e2e(DefaultRunIsOneLifeWithAHealthLinePerFlightAndASummary 0
  STDOUT "flight +1 usage .*\nflight +60 usage [^\n]*truth[^\n]*\nsummary \\(local, as fast as possible\\):\n[^\n]*, features 60, [^\n]*\n  engine input checks: 0 frames dropped \\([^\n]*\\), 0 BIT runs tainted\n.*detection: .*\ntiming:\n  loop period [^\n]*\n  engine step [^\n]*\n  \\(no jitter or deadline misses: not paced")
ehsa_hil_e2e(DurationLimitsTheSimulatedTime 0 ARGS --duration-s 2.5 --quiet
  STDOUT "frames 2500, reports 2500, .*simulated 2\\.500 s")
ehsa_hil_e2e(UnknownModeExitsWith2 2 ARGS --mode bogus STDERR "^ehsa-hil: error: --mode")
ehsa_hil_e2e(MalformedPeerExitsWith2 2 ARGS --mode rig --peer nowhere
  STDERR "^ehsa-hil: error: --peer: 'nowhere': bad endpoint")
ehsa_hil_e2e(BadParamExitsWith2NamingTheKey 2 ARGS --param leakage.k1_m3_s_pa=abc
  STDERR "leakage\\.k1_m3_s_pa")
ehsa_hil_e2e(TooShortBitExitsWith2 2 ARGS --bit-level-s 0.05
  STDERR "produced no pressure-gain feature")
ehsa_hil_e2e(NonPositiveTimeoutExitsWith2 2 ARGS --report-timeout-s 0 STDERR "must be > 0")
# Port 9 (discard) on loopback has no UDP listener in a test environment: the datagrams are
# refused and no report comes back.
ehsa_hil_e2e(RigWithoutAnExternalSideExitsWith4 4
  ARGS --mode rig --peer 127.0.0.1:9 --report-timeout-s 0.1 --flights 2 --healthy-flights 1
  STDERR "no report from 127\\.0\\.0\\.1:9")
ehsa_hil_e2e(ExternalThatReceivesNothingExitsWith4 4
  ARGS --mode external --listen 0 --first-frame-timeout-s 0.2
  STDOUT "listening on 127\\.0\\.0\\.1:[0-9]+" STDERR "no sensor frame received")
