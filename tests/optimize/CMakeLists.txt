# The walk optimizer: objectives and search space (unit), and a real two-worker
# Dask LocalCluster through a tiny optimization with a resume (optimize).
foreach(suite unit cluster)
  add_test(NAME optimizer_${suite}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/optimizer_test.py
                   ${CMAKE_BINARY_DIR} ${suite})
endforeach()
set_tests_properties(optimizer_unit PROPERTIES LABELS unit TIMEOUT 60)
set_tests_properties(optimizer_cluster PROPERTIES LABELS optimize TIMEOUT 600)
