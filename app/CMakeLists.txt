add_subdirectory(editor)
add_subdirectory(cli)
