# Browser tests (label web): skyweave's pages in Debian's headless Chromium driven by Playwright (tests/web/package.json;
# scripts/install-test-deps installs both). Screenshots and pages are kept in the build folder's test-artifacts/.
if(SKYWEAVE_HAVE_REPORT)
  add_test(NAME Web.ReportPlotsHaveDataAndLargeSwarmLoadsFast
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_web_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR}/test-artifacts/report)
  set_tests_properties(Web.ReportPlotsHaveDataAndLargeSwarmLoadsFast PROPERTIES LABELS "web;report" TIMEOUT 900)
endif()
# The web view end to end in headless Chromium (view_e2e.mjs): live three-MAV and 1000-MAV runs, pause/resume, the
# replay of `skyweave view`; screenshots and frame rates land in this folder of the build (view-*.png, view-e2e.json).
# Needs the view in the build (SKYWEAVE_WITH_VIEW) and Debian's chromium (scripts/install-test-deps installs it);
# without chromium the test is skipped (exit 77), not passed.
if(SKYWEAVE_WITH_VIEW)
  add_test(NAME Web.ViewLiveAndReplayInChromium
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_e2e.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR}
                   ${SKYWEAVE_VIEW_DIR}/node_modules ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(Web.ViewLiveAndReplayInChromium PROPERTIES LABELS "web;integration" TIMEOUT 600
                       SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
  # Under a sanitizer the view's own thread costs several times more per frame, and its budget (5 % of a core,
  # src/io/live_view.cpp) lowers the frame rate by design: 9.6 frames/s for 1000 MAVs under ASan on a busy host
  # (2026-12-18), against 15 in a release build. The release build (make test) keeps the 10 frames/s floor.
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    set_tests_properties(Web.ViewLiveAndReplayInChromium PROPERTIES ENVIRONMENT "SKYWEAVE_VIEW_MIN_FPS=5")
  endif()
endif()
# --view changes no output file, with nobody watching and with headless Chromium watching (300 MAVs, ~10 s each)
if(SKYWEAVE_WITH_VIEW)
  add_test(NAME Web.ViewLeavesOutputsByteIdentical
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_outputs_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR}
                   ${SKYWEAVE_VIEW_DIR}/node_modules ${CMAKE_CURRENT_BINARY_DIR}/view-outputs)
  set_tests_properties(Web.ViewLeavesOutputsByteIdentical PROPERTIES LABELS "web;integration" TIMEOUT 300
                       SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
# bad --view / skyweave view input: exit 2 with the option named, no run folder (fixed port 47100: the view's range)
if(SKYWEAVE_WITH_VIEW)
  add_test(NAME Web.ViewBadInputExitsTwo COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_cli_test.sh $<TARGET_FILE:skyweave>
                                                 ${PROJECT_SOURCE_DIR})
  set_tests_properties(Web.ViewBadInputExitsTwo PROPERTIES LABELS "web;cli" TIMEOUT 120)
endif()
