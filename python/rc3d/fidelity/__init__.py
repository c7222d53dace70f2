"""simserver-lite's fidelity tools: the recording helpers used against the stock
rcssserver3d 0.7.3 (beam_shim, script_agent, lost_command_agent, two_agents,
timed_agent), the comparisons (path, ode_trace_diff) and the side-by-side runs
(closed_loop, speed). `./run fidelity TOOL --help` for each.

The tools that start a stock server need its refserver build (--stock REF) and
the refserver scripts (start_server.sh, stop_server.sh, replay.py, record.py,
compare.py, run_ut_agent.sh): --tools DIR, or the environment variable
RC3D_STOCK_TOOLS_DIR (stock.TOOLS_ENV).
"""
