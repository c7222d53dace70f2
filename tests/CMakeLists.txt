add_subdirectory(nao)
