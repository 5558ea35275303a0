# skyweave as a package: install it into a temporary prefix, build examples/out-of-tree-mission against it and fly
# it; and the loader's errors for libraries that are not mission plug-ins of this skyweave version.
add_test(NAME Package.InstallBuildFlyOutOfTreeMission
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER} ${SKYWEAVE_HAVE_NS3})
set_tests_properties(Package.InstallBuildFlyOutOfTreeMission PROPERTIES LABELS package TIMEOUT 180)

# Libraries the loader must refuse, built with the same helper as real plug-ins.
skyweave_add_mission_library(skyweave_test_wrong_version wrong_version_plugin.cpp)
skyweave_add_mission_library(skyweave_test_no_entry no_entry_plugin.cpp)
skyweave_add_mission_library(skyweave_test_throwing throwing_plugin.cpp)
skyweave_add_mission_library(skyweave_test_clashing clashing_plugin.cpp)
foreach(plugin IN ITEMS wrong_version no_entry throwing clashing)
  target_compile_options(skyweave_test_${plugin} PRIVATE ${SKYWEAVE_WARNINGS})
endforeach()
add_test(NAME Package.MissionPluginErrorsExitTwo
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plugin_errors_test.sh $<TARGET_FILE:skyweave> ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:skyweave_test_wrong_version> $<TARGET_FILE:skyweave_test_no_entry>
                 $<TARGET_FILE:skyweave_test_throwing> $<TARGET_FILE:skyweave_test_clashing>)
set_tests_properties(Package.MissionPluginErrorsExitTwo PROPERTIES LABELS package TIMEOUT 60)
