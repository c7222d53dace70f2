"""The kick-off settle rule over sockets: when the runner sends (kickOff Left)(playMode
PlayOn) after the agent has beamed to its start pose. Its numbers are the scenario
library's (scenario::KickoffRule, in `rc3d-scenario json` as "kickoff"), which
rc3d-episode applies in process, so in-process and socket runs kick off alike."""

import math
import time

KICKOFF_COMMANDS = ("(kickOff Left)", "(playMode PlayOn)")

# A server without rc3dGT (the stock rcssserver3d): kick off once the scene graph
# has shown the torso at the start pose for SETTLE_SCENE_SAMPLES updates (one
# simulated second at the stock monitor step, 0.04 s: a sync-mode server can run
# 100 times faster than the wall clock, and the agent's kick-off wait is simulated
# time) or SCENE_SETTLE_WALL_S of wall time, whichever comes first; after
# KICKOFF_ANYWAY_S of wall time since the agent started, anyway. The scene graph is
# looked at once SETTLE_SCENE_SAMPLES monitor messages came or SCENE_WAIT_S passed.
SETTLE_SCENE_SAMPLES = 25
SCENE_SETTLE_WALL_S = 1.0
SCENE_WAIT_S = 2.0
KICKOFF_ANYWAY_S = 10.0


class KickoffRule:
    """Asked every few milliseconds while the agent waits for the kick-off: is it time?"""

    def __init__(self, scenario, scene_only, agent_started_s, clock=time.time):
        """scenario: `rc3d-scenario json` (its start point and "kickoff" numbers: the
        torso within at_start_radius_m of the start for settle_s of server time);
        scene_only: the server may send no rc3dGT (a running --server) so the scene
        graph can decide; agent_started_s: clock() when the agent was started."""
        self.start_xy = (scenario["start"]["x_m"], scenario["start"]["y_m"])
        self.radius_m = scenario["kickoff"]["at_start_radius_m"]
        self.settle_s = scenario["kickoff"]["settle_s"]
        self.scene_only = scene_only
        self.agent_started_s = agent_started_s
        self.clock = clock
        self.beamed_at = None  # server time of the first rc3dGT sample at the start
        self.scene_beamed_wall = None  # clock() when the scene graph first showed it
        self.scene_beamed_n = 0

    def _at_start(self, x, y):
        return math.hypot(x - self.start_xy[0], y - self.start_xy[1]) < self.radius_m

    def due(self, monitor):
        """True once the monitor's samples say the robot has settled at its start."""
        now = self.clock()
        s = monitor.latest()
        if s and self._at_start(s[1]["torso"][0], s[1]["torso"][1]):
            if self.beamed_at is None:
                self.beamed_at = s[0]
            return s[0] - self.beamed_at >= self.settle_s
        if not (self.scene_only and monitor.gt_messages == 0 and
                (monitor.messages >= SETTLE_SCENE_SAMPLES or
                 now - self.agent_started_s > SCENE_WAIT_S)):
            return False
        pose = monitor.latest_scene()
        if pose and self._at_start(pose[2], pose[3]) and self.scene_beamed_wall is None:
            self.scene_beamed_wall = now
            self.scene_beamed_n = len(monitor.scene_samples)
        settled = self.scene_beamed_wall is not None and (
            now - self.scene_beamed_wall >= SCENE_SETTLE_WALL_S or
            len(monitor.scene_samples) - self.scene_beamed_n >= SETTLE_SCENE_SAMPLES)
        return settled or now - self.agent_started_s > KICKOFF_ANYWAY_S
