"""Referee scenarios on both servers: scripted agents and trainer commands cycle by
cycle (scenario, agents, session), the referee trace they give and its comparison
(monitor_log, trace), one run on a fresh server (run), the command line
(`./run referee`, __main__) and the per-half counts of a game (counts).
"""
