# Runs COMMAND (a ;-list) and writes its standard output to OUTPUT: the build makes the man page
# and the completion scripts with the armlint it just built.
execute_process(COMMAND ${COMMAND} OUTPUT_FILE ${OUTPUT} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  file(REMOVE ${OUTPUT})
  message(FATAL_ERROR "${COMMAND} failed: ${status}")
endif()
