# The user guide's pictures, drawn by the program (scripts/make_docs_images.sh); not part of
# ALL: the search takes a few seconds and the picture is kept in the source tree.
add_custom_target(docs_images
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/make_docs_images.sh $<TARGET_FILE:isoemp>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  DEPENDS isoemp
  COMMENT "Drawing docs/images/golf_lwr4.png (isoemp run --png)"
  VERBATIM)
