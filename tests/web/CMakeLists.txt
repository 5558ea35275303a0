# Browser tests (label web): skyweave's pages in Debian's headless Chromium driven by Playwright (tests/web/package.json;
# scripts/install-test-deps installs both). Screenshots and pages are kept in the build folder's test-artifacts/.
if(SKYWEAVE_HAVE_REPORT)
  add_test(NAME Web.ReportPlotsHaveDataAndLargeSwarmLoadsFast
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_web_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR}/test-artifacts/report)
  set_tests_properties(Web.ReportPlotsHaveDataAndLargeSwarmLoadsFast PROPERTIES LABELS "web;report" TIMEOUT 900)
endif()
