"""Putting a long-lived server's game back before a run, so that a server that ran many
scenarios never reaches half time or GameOver and the last run's robot is gone."""

import time

from rc3d.runner.errors import RunnerError

# The clock stops (BeforeKickOff freezes it, protocol.md §9.2) and restarts from 0.
# Both the stock rcssserver3d (TrainerCommandParser) and simserver-lite accept them.
RESET_COMMANDS = ("(playMode BeforeKickOff)", "(time 0)")
ROBOT_GONE_TIMEOUT_S = 30.0
FULL_STATE_EVERY_S = 1.0  # how often the wait asks for a full scene graph
POLL_S = 0.05


def reset_game(monitor, log, timeout_s=ROBOT_GONE_TIMEOUT_S, clock=time.monotonic,
               sleep=time.sleep):
    """Reset the game and wait until no robot with our team side and number is left
    in the scene (the previous run's agent, until the server drops it). Returns the
    seconds waited; clock and sleep are the wait's time source."""
    monitor.send(*RESET_COMMANDS)
    waited = wait_robot_gone(monitor, timeout_s, clock, sleep)
    log(f"    game reset: {''.join(RESET_COMMANDS)}; previous robot gone after {waited:.1f} s")
    return waited


def wait_robot_gone(monitor, timeout_s, clock=time.monotonic, sleep=time.sleep):
    """Seconds until the scene (rc3dGT, else a full scene graph) shows no robot
    monitor.key; asks for a full state every FULL_STATE_EVERY_S."""
    t0 = asked = clock()
    while True:
        seen = monitor.gt_messages > 0 or monitor.scene.full_states > 0
        if seen and not monitor.robot_present():
            return clock() - t0
        if clock() - t0 > timeout_s:
            raise RunnerError(f"a robot {monitor.key[0]} {monitor.key[1]} is still on the field "
                              f"after {timeout_s:g} s: another agent holds that number on "
                              "this server")
        if clock() - asked > FULL_STATE_EVERY_S:
            monitor.send("(reqfullstate)")
            asked = clock()
        sleep(POLL_S)
