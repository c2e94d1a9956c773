# CPack pre-build script: the staged executables lose the .comment and .note sections as well, as
# Debian's dh_strip does (CPACK_STRIP_FILES calls strip without options; lintian notes the rest).
file(GLOB executables "${CPACK_TEMPORARY_INSTALL_DIRECTORY}/usr/bin/*")
foreach(executable IN LISTS executables)
  execute_process(COMMAND strip --remove-section=.comment --remove-section=.note "${executable}"
                  RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "strip ${executable} failed")
  endif()
endforeach()
