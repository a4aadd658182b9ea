# tests/install: `cmake --install` this build into a scratch prefix, then configure, build and run
# a project outside cavern (tests/install/app) against the installed package only.
add_test(NAME install_package_outside_project
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
          -DAPP_DIR=${CMAKE_CURRENT_SOURCE_DIR}/app -DDISPLAY_JSON=${PROJECT_SOURCE_DIR}/display_configs/cave4.json
          -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallTest.cmake)
set_tests_properties(install_package_outside_project PROPERTIES LABELS e2e TIMEOUT 600 RUN_SERIAL TRUE
  PASS_REGULAR_EXPRESSION "outside_app: walls 4 views 8 covered [1-9][0-9]*")
