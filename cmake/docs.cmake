# The API reference: cmake --build build --target fx9_docs -> build/docs/html/index.html.
# The public headers document their entry points in // comments; Doxygen reads them as its own
# /// comments through an input filter, so the headers stay as they are.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME fx9)
  set(DOXYGEN_PROJECT_BRIEF "Direct3D 9 effects (.fx) on OpenGL")
  set(DOXYGEN_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/docs)
  set(DOXYGEN_EXTRACT_ALL YES)
  set(DOXYGEN_JAVADOC_AUTOBRIEF YES)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_QUIET YES)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
  set(DOXYGEN_STRIP_FROM_PATH ${PROJECT_SOURCE_DIR})
  set(DOXYGEN_INPUT_FILTER "sh ${PROJECT_SOURCE_DIR}/cmake/doxygen_filter.sh")
  doxygen_add_docs(fx9_docs ${PROJECT_SOURCE_DIR}/base/include ${PROJECT_SOURCE_DIR}/fx/include
    ${PROJECT_SOURCE_DIR}/runtime/include ${PROJECT_SOURCE_DIR}/hostmath/include
    COMMENT "fx9 API reference (build/docs/html/index.html)")
endif()
