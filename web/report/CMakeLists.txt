# The run report's front end (skyweave report): web/report/ is an npm project (Observable Plot, esbuild) whose
# bundle, one HTML template, is embedded into the program as bytes. Built when node and npm are found
# (SKYWEAVE_WITH_REPORT AUTO), required with ON, left out with OFF; without it `skyweave report` says so (exit 2).
# `npm ci` installs exactly package-lock.json into the build folder (web/report/npm/); nothing is fetched at run time.
set(SKYWEAVE_WITH_REPORT AUTO CACHE STRING "Build the run report's front end (needs node and npm at build time): AUTO, ON or OFF")
set_property(CACHE SKYWEAVE_WITH_REPORT PROPERTY STRINGS AUTO ON OFF)

set(report_cpp ${CMAKE_CURRENT_BINARY_DIR}/report_bundle.cpp)
set(SKYWEAVE_HAVE_REPORT OFF)
if(NOT SKYWEAVE_WITH_REPORT STREQUAL "OFF")
  find_program(SKYWEAVE_NODE node)
  find_program(SKYWEAVE_NPM npm)
  if(SKYWEAVE_NODE AND SKYWEAVE_NPM)
    set(SKYWEAVE_HAVE_REPORT ON)
  elseif(SKYWEAVE_WITH_REPORT STREQUAL "ON")
    message(FATAL_ERROR "SKYWEAVE_WITH_REPORT=ON needs node and npm (Debian: nodejs npm)")
  endif()
endif()
set(SKYWEAVE_HAVE_REPORT ${SKYWEAVE_HAVE_REPORT} PARENT_SCOPE)

if(SKYWEAVE_HAVE_REPORT)
  set(src ${CMAKE_CURRENT_SOURCE_DIR})
  set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)  # this build folder's own node_modules
  file(MAKE_DIRECTORY ${npm_dir})
  set(stamp ${npm_dir}/npm-ci.stamp)
  set(template ${CMAKE_CURRENT_BINARY_DIR}/report-template.html)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -E copy ${src}/package.json ${src}/package-lock.json ${npm_dir}
    COMMAND ${SKYWEAVE_NPM} ci --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    WORKING_DIRECTORY ${npm_dir}
    DEPENDS ${src}/package.json ${src}/package-lock.json
    COMMENT "web/report: npm ci")
  add_custom_command(OUTPUT ${template}
    COMMAND ${CMAKE_COMMAND} -E copy ${src}/build.mjs ${npm_dir}/build.mjs
    COMMAND ${SKYWEAVE_NODE} ${npm_dir}/build.mjs ${template} ${src}
    DEPENDS ${stamp} ${src}/build.mjs ${src}/src/main.js ${src}/src/report.css ${src}/src/template.html
    COMMENT "web/report: bundling the report page (esbuild)")
  add_custom_command(OUTPUT ${report_cpp}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${template} -DOUTPUT=${report_cpp} -P ${src}/embed.cmake
    DEPENDS ${template} ${src}/embed.cmake
    COMMENT "web/report: embedding the report page")
else()
  file(WRITE ${report_cpp}.new
    "// generated: this build has no report front end (SKYWEAVE_WITH_REPORT, node and npm)\n"
    "#include \"report_bundle.hpp\"\n"
    "std::string_view skyweave::report_template() { return {}; }\n")
  file(COPY_FILE ${report_cpp}.new ${report_cpp} ONLY_IF_DIFFERENT)
endif()

add_library(skyweave_report_bundle STATIC ${report_cpp})
skyweave_target_defaults(skyweave_report_bundle)
target_include_directories(skyweave_report_bundle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
