add_test(NAME Package.ConsumerBuildsAgainstInstall
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Package.ConsumerBuildsAgainstInstall PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
