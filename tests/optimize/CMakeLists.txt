# The walk optimizer: objectives, search space and the package zip for remote
# workers (unit), and a real two-worker Dask LocalCluster through a tiny
# optimization with a resume (optimize).
rc3d_add_python_test(optimizer_unit SCRIPT optimizer_test.py ARGS ${CMAKE_BINARY_DIR} unit
                     LABELS unit TIMEOUT 60)
rc3d_add_python_test(optimizer_cluster SCRIPT optimizer_test.py ARGS ${CMAKE_BINARY_DIR} cluster
                     LABELS optimize TIMEOUT 600)
# The get-up optimizer: its pieces, and one candidate in process (about 4 s).
rc3d_add_python_test(get_up_optimizer_test SCRIPT get_up_optimizer_test.py
                     ARGS ${CMAKE_BINARY_DIR} LABELS scenario TIMEOUT 120)
