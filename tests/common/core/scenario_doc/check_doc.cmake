# Fails when DOC differs from what GENERATOR prints (docs/SCENARIO.md is generated, checked in).
#   cmake -DGENERATOR=<stt-scenario-doc> -DDOC=<docs/SCENARIO.md> -P check_doc.cmake
execute_process(COMMAND ${GENERATOR} OUTPUT_VARIABLE generated RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${GENERATOR} failed: ${rc}")
endif()
if(NOT EXISTS ${DOC})
  message(FATAL_ERROR "${DOC} is missing; run: stt-scenario-doc > docs/SCENARIO.md")
endif()
file(READ ${DOC} checked_in)
if(NOT generated STREQUAL checked_in)
  message(FATAL_ERROR "${DOC} is not what the parameter table generates; run: "
                      "stt-scenario-doc > docs/SCENARIO.md")
endif()
