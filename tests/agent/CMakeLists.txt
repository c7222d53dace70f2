# Agent: world model, filters, behaviour, options, the cycle (unit); TCP client over loopback (protocol).
rc3d_add_gtest(agent_world_model_test
  SOURCES orientation_filter_test.cpp world_model_test.cpp
  LIBS rc3d_agent
  LABELS unit)
rc3d_add_gtest(agent_localizer_test
  SOURCES camera_test.cpp localizer_test.cpp
  LIBS rc3d_agent
  LABELS unit)
rc3d_add_gtest(agent_tcp_client_test
  SOURCES tcp_client_test.cpp
  LIBS rc3d_agent Boost::boost Threads::Threads
  LABELS protocol)
rc3d_add_gtest(agent_get_up_test
  SOURCES get_up_test.cpp get_up_params_test.cpp
  LIBS rc3d_agent
  LABELS unit)
# AgentCycle as bytes in, bytes out: the stock server's recorded percepts, no socket.
rc3d_add_gtest(agent_cycle_test
  SOURCES agent_cycle_test.cpp
  LIBS rc3d_agent
  LABELS unit)
# The kick motions and the selector's kick states, with a stand-in walk: no simulator.
rc3d_add_gtest(agent_kick_test
  SOURCES kick_test.cpp
  LIBS rc3d_agent
  LABELS unit)
