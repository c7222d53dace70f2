"""One match: the server (simserver-lite started here, or a running HOST:PORT), both
teams, the kick-offs of both halves, the game followed on the monitor port until game
over (or the end of the one half asked for), then everything started here stopped and
the results written (rc3d.match.results).

Short halves (--half-time S below the rule's 300 s) end by the trainer's `(time t)`:
at S the clock is set to 300 (the server's half time: BeforeKickOff, half 2), in the
second half at 300 + S to 600 (GameOver), so the server's own rules end each half.
"""

import os
import subprocess
import threading
import time

from rc3d.match import results
from rc3d.match.game import CLOCK_STOPPED, SIDES, GameRecord
from rc3d.match.stock_server import StockServer
from rc3d.match.teams import Team, die_with_parent, expand
from rc3d.runner.errors import RunnerError
from rc3d.runner.ground_truth import parse_gt, parse_gt_ball
from rc3d.runner.monitor import Monitor
from rc3d.runner.processes import start_server, tool
from rc3d.runner.scene import MonitorView
from rc3d.runner.sockets import shut_down

RULE_HALF_TIME_S = 300.0  # RuleHalfTime (protocol.md §8)
SETTLE_SIM_S = 2.0  # simulated time between the last player's arrival and a kick-off
SETTLE_WALL_S = 3.0  # the same without rc3dGT (a server whose clock we cannot see)
STALL_WALL_S = 60.0  # a running game clock that stands this long ends the match
LEFT_INIT_TIMEOUT_S = 60.0  # the left team's first init, before the right team starts
POLL_S = 0.05


class ServerGone(RunnerError):
    """The server closed the monitor connection or exited."""


class MatchMonitor(Monitor):
    """The monitor connection, feeding every message into a GameRecord."""

    def __init__(self, host, port):
        self.record = GameRecord()
        self.view = MonitorView()  # the scene graph, read until rc3dGT comes
        self.record_lock = threading.Lock()
        self.closed = False
        super().__init__(host, port, track_scene=False)

    def _read(self):
        super()._read()
        self.closed = True

    def _handle(self, msg):
        with self.record_lock:
            if msg.startswith("(rc3dGT"):
                parsed = parse_gt(msg)
                if parsed:
                    self.record.apply_gt(parsed[0], parsed[1], parse_gt_ball(msg))
            else:
                self.record.apply_message(msg)
                if self.record.gt_messages == 0:
                    self._scene(msg)

    def _scene(self, msg):
        """Positions from the scene graph, for a server that sends no rc3dGT."""
        try:
            self.view.feed(msg)
        except ValueError:
            return
        if self.view.full_states:
            self.record.apply_scene(self.view.robots(), self.view.ball())

    def state(self):
        """(half, game time, play mode, score copy, sim time, gt messages)."""
        with self.record_lock:
            r = self.record
            return r.half, r.time_s, r.play_mode, dict(r.score), r.sim_time_s, r.gt_messages


class Match:
    """The processes and the state of one match; `run()` plays it."""

    def __init__(self, cfg, log):
        self.cfg, self.log = cfg, log
        self.out_dir = cfg.out_dir
        self.server_proc = self.server_cmd = self.stock = None
        self.monitor = None
        self.teams = {}
        self.ended, self.message = None, ""
        self.game_log = None
        self.sent = set()  # the one-off trainer commands already sent
        self.goals_told = 0
        self.wall0 = time.time()

    # --- start ------------------------------------------------------------------
    def start_server(self):
        cfg = self.cfg
        if cfg.server == "stock":
            self.stock = StockServer(self.out_dir, cfg.seed, real_time=not cfg.sync)
            self.server_cmd = self.stock.command
            return "127.0.0.1", self.stock.port, self.stock.mport
        if cfg.server != "lite":
            host, _, port = cfg.server.rpartition(":")
            if not host or not port.isdigit():
                raise RunnerError(f"--server {cfg.server}: expected lite, stock or HOST:PORT")
            self.server_cmd = f"running server {cfg.server} (monitor port {cfg.monitor_port})"
            return host, int(port), cfg.monitor_port
        extra = []
        if cfg.physics_threads > 1:
            extra += ["--physics-threads", str(cfg.physics_threads)]
        if server_records(cfg.build):
            self.game_log = os.path.join(self.out_dir, "game.log")
            extra += ["--record", self.game_log]
        self.server_proc, port, mport, self.server_cmd = start_server(
            cfg.build, self.out_dir, cfg.seed, sync=cfg.sync, ground_truth_log=False,
            extra_args=extra, preexec_fn=die_with_parent, sync_timeout_s=cfg.sync_timeout_s)
        return "127.0.0.1", port, mport

    def start_team(self, side, host, port, mport):
        cfg = self.cfg
        log_dir = os.path.join(self.out_dir, f"{side}-players")
        os.makedirs(log_dir, exist_ok=True)
        cmd = expand(getattr(cfg, side), host, port, mport, cfg.team_names[side],
                     cfg.players, log_dir)
        self.log(f"    {side}: {cmd}")
        self.teams[side] = Team(side, cmd, os.path.join(self.out_dir, f"{side}.log"))

    def wait_for(self, what, done, timeout_s):
        """Poll done() until true; False after timeout_s or when the server is gone."""
        deadline = time.time() + timeout_s
        while time.time() < deadline:
            if done():
                return True
            if self.server_gone():
                raise ServerGone(f"the server went away while waiting for {what}")
            time.sleep(POLL_S)
        return False

    def line_up(self, host, port, mport):
        """Left team first (the first team to init plays left), then the right; wait
        for every player, then for them to settle."""
        self.start_team("left", host, port, mport)
        rec = self.monitor.record
        if not self.wait_for("the left team", lambda: rec.teams["left"] or
                             self.team_failed("left"), LEFT_INIT_TIMEOUT_S):
            raise RunnerError(f"the left team did not init within {LEFT_INIT_TIMEOUT_S:g} s "
                              f"(see {self.teams['left'].log_path})")
        self.check_team_started("left")
        self.start_team("right", host, port, mport)
        n = self.cfg.players
        everyone = self.wait_for(
            "the players", lambda: all(rec.on_field(s) >= n for s in SIDES) or
            self.team_failed("right"), self.cfg.connect_timeout_s)
        self.check_team_started("right")
        counts = {s: rec.on_field(s) for s in SIDES}
        if not everyone:
            if min(counts.values()) == 0:
                raise RunnerError(f"a team has no player on the field after "
                                  f"{self.cfg.connect_timeout_s:g} s: {counts}")
            self.log(f"    warning: not every player came ({counts}); kicking off anyway")
        self.settle()

    def team_failed(self, side):
        return self.teams[side].exited() is not None

    def check_team_started(self, side):
        code = self.teams[side].exited()
        if code is not None:
            raise RunnerError(f"the {side} team's command exited ({code}) before the "
                              f"kick-off (see {self.teams[side].log_path})")

    def settle(self):
        """Wait SETTLE_SIM_S of simulated time (the players beam and stand), or
        SETTLE_WALL_S of wall time on a server without rc3dGT."""
        if self.monitor.state()[5] == 0:
            time.sleep(SETTLE_WALL_S)
            return
        t0 = self.monitor.state()[4]
        self.wait_for("the players to settle",
                      lambda: (self.monitor.state()[4] or 0) - (t0 or 0) >= SETTLE_SIM_S, 30.0)

    # --- the game -----------------------------------------------------------------
    def server_gone(self):
        return self.monitor.closed or (self.server_proc is not None and
                                       self.server_proc.poll() is not None) or \
            (self.stock is not None and not self.stock.alive())

    def trainer_once(self, key, *commands):
        if key not in self.sent:
            self.sent.add(key)
            self.monitor.send(*commands)
            self.log(f"    trainer: {' '.join(commands)}")

    def step(self, half, t, mode):
        """The harness's part of the rules at one poll: kick-offs and short halves.
        Returns the reason the match ends now, or None."""
        cfg = self.cfg
        short = cfg.half_time_s < RULE_HALF_TIME_S
        if mode == "GameOver":
            return "game over"
        if half == 2 and cfg.halves == 1:
            return "half over"
        if half == 1 and short and t is not None and t >= cfg.half_time_s:
            if cfg.halves == 1:
                return "half over"
            self.trainer_once("time1", f"(time {RULE_HALF_TIME_S:g})")
        if half == 2 and mode == "BeforeKickOff" and "kickoff2" not in self.sent:
            self.settle()
            self.trainer_once("kickoff2", "(kickOff Right)")
        if half == 2 and short and t is not None and \
                t >= RULE_HALF_TIME_S + cfg.half_time_s:
            self.trainer_once("time2", f"(time {2 * RULE_HALF_TIME_S:g})")
        return None

    def follow(self):
        """Poll the game until it ends; sets self.ended and self.message."""
        last_print, last_t, stall_since = 0.0, None, time.time()
        while True:
            if self.server_gone():
                self.ended = "server went away"
                return
            half, t, mode, score, _, _ = self.monitor.state()
            reason = self.step(half, t, mode)
            if reason:
                self.ended = reason
                return
            now = time.time()
            if t != last_t or mode in CLOCK_STOPPED:
                last_t, stall_since = t, now
            elif now - stall_since > STALL_WALL_S:
                self.ended = "stalled"
                self.message = f"the game clock stood at {t} s for {STALL_WALL_S:g} s"
                return
            if now - self.wall0 > self.cfg.wall_limit_s:
                self.ended = "wall time limit"
                return
            self.note_team_exits()
            self.note_goals()
            if all(tm.exited() is not None for tm in self.teams.values()):
                self.ended = "both teams exited"
                return
            if now - last_print >= self.cfg.progress_s:
                last_print = now
                self.log(progress_line(self.monitor.record.teams, half, t, mode, score,
                                       now - self.wall0))
            time.sleep(POLL_S)

    def note_goals(self):
        """A line for every goal the record has that was not told yet."""
        with self.monitor.record_lock:
            goals = self.monitor.record.goals[self.goals_told:]
        for g in goals:
            self.goals_told += 1
            self.log(f"    goal {g['side']} at {g['time_s']} s (half {g['half']})")

    def note_team_exits(self):
        for side, tm in self.teams.items():
            if tm.exited() is not None and not tm.exit_seen:
                tm.exit_seen = True
                self.log(f"    warning: the {side} team's command exited ({tm.exited()})")

    def run(self):
        cfg = self.cfg
        try:
            host, port, mport = self.start_server()
            self.log(f"==> match {cfg.match_id}: server {self.server_cmd}")
            self.monitor = MatchMonitor(host, mport)
            self.monitor.send("(rc3dGroundTruth on)")
            self.line_up(host, port, mport)
            self.monitor.send("(kickOff Left)")
            self.sent.add("kickoff1")
            self.log("    kick-off (left)")
            self.follow()
        except ServerGone:
            self.ended = "server went away"
        except RunnerError as e:
            self.ended, self.message = "error", str(e)
        except OSError as e:  # a trainer command to a server that has gone
            gone = self.monitor is not None and self.server_gone()
            self.ended = "server went away" if gone else "error"
            self.message = str(e)
        except KeyboardInterrupt:
            self.ended, self.message = "interrupted", "stopped by the user"
        finally:
            self.stop_all()
        if self.ended == "server went away" and self.monitor is not None:
            half, t, mode, score, _, _ = self.monitor.state()
            self.message = (f"the server went away at game time {t} s (half {half}, "
                            f"{mode}, score {score['left']}:{score['right']}); results "
                            "so far written")
        return self.finish()

    def stop_all(self):
        # The server first: its game log then ends with every robot on the field (the
        # teams leaving one by one would be its last full states); the players see
        # their connections close, and what is left of them is stopped next.
        shut_down(None, self.monitor, False, self.server_proc)
        if self.stock is not None:
            self.stock.stop()
            self.game_log = self.stock.game_log(os.path.join(self.out_dir, "game.log"))
        for tm in self.teams.values():
            tm.stop()

    def finish(self):
        rec = self.monitor.record if self.monitor else GameRecord()
        info = self.describe()
        if info["game_log"] and self.cfg.video:
            info["video"] = results.render_video(self.game_log, self.out_dir, self.log)
        return results.write_all(self.out_dir, rec, info)

    def describe(self):
        cfg = self.cfg
        return {"match_id": cfg.match_id, "ended": self.ended, "message": self.message,
                "server": self.server_cmd, "sync": cfg.sync, "seed": cfg.seed,
                "halves": cfg.halves, "half_time_s": cfg.half_time_s,
                "commands": {s: tm.command for s, tm in self.teams.items()},
                "wall_s": round(time.time() - self.wall0, 1),
                "game_log": self.game_log if self.game_log and os.path.exists(self.game_log)
                else None}


def progress_line(teams, half, t, mode, score, wall_s):
    tt = f"{t:6.1f}" if t is not None else "     -"
    return (f"    half {half}  t {tt} s  {teams['left'] or 'left'} {score['left']}:"
            f"{score['right']} {teams['right'] or 'right'}  {mode or '-'}  "
            f"(wall {wall_s:.0f} s)")


def server_records(build):
    """Can this simserver-lite write a game log (`--record FILE` in its --help)?"""
    exe = tool(build, "simserver-lite", "simserver-lite")
    out = subprocess.run([exe, "--help"], capture_output=True, text=True, timeout=10)
    return "--record" in out.stdout + out.stderr


def run_match(cfg, log=print):
    """Play one match as cfg says (rc3d.match.__main__ builds it); the summary dict
    that score.json holds."""
    os.makedirs(cfg.out_dir, exist_ok=True)
    return Match(cfg, log).run()
