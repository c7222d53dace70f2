add_subdirectory(nao)
# Walk engine targets (issue 3) are added below the NAO model.
