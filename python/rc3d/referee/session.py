"""One referee scenario on one running server, in lock step: every cycle the harness
takes each agent's percept, sends the trainer commands due, then every agent's reply
(the first agent, the pacer, last), so that the server's next cycle starts only
then (sync mode) and each command lands in the cycle it is meant for.

Setup: the agents connect one after another (each once the previous one has been
initialised and has left the place where robots are built), init, beam and settle
for SETTLE_CYCLES. A probe `(time 1)` then finds which cycles the server reads
trainer commands in (its GS shows t = 1 from that cycle on); cycle 0 is the next
such cycle, where the harness resets the clock with `(time 0)` before the
scenario's own commands. A command (trainer or agent) for cycle c goes out with the
replies to the percepts of cycle c - 2: both servers read a reply to the percept
made at the end of cycle k at the start of cycle k + 2, and the trainer's commands
in the cycle that reads the agents' replies sent after them, if it is a trainer
cycle (every 2nd).
"""
import select
import time

from rc3d.referee.agents import BEAM_MESSAGE, NEXT_AGENT_MESSAGE, AgentError, ScriptedAgent
from rc3d.referee.monitor_log import MonitorError, MonitorLog, assign_cycles

SETTLE_CYCLES = 100  # after the last beam: robots come to rest, a refused one lands
PROBE, PROBE_T = "(time 1)", 1.0
EXTRA_CYCLES = 10  # run on past the end so that the last monitor messages are in
NEW_AGENT_WAIT_S = 0.05  # how long a new connection's first percepts are waited for
ACCEPT_WAIT_S = 0.05  # time for the server to accept a new connection
READ_TIMEOUT_S = 30
FINAL_DRAIN_S = 0.3


class SessionError(Exception):
    """A run that cannot go on, with the reason."""


class Session:
    def __init__(self, scn, host, agent_port, monitor_port, log=lambda s: None):
        self.scn, self.host = scn, host
        self.agent_port, self.monitor_port = agent_port, monitor_port
        self.log = log
        self.agents, self.monitor = [], None
        self.gs = {a["name"]: [] for a in scn["agents"]}  # name -> [(round, Percept)]
        self.cycle0 = None  # the round (pacer message number) of scenario cycle 0
        self.ready_round = self.probe_round = None
        self.events = {}  # scenario cycle -> events
        for event in scn["timeline"]:
            self.events.setdefault(event["cycle"], []).append(event)

    # ------------------------------------------------------------------ reading

    def _sockets(self):
        return [a for a in self.agents if not a.closed] + ([self.monitor] if self.monitor else [])

    def _pump(self, timeout_s):
        ready, _, _ = select.select(self._sockets(), [], [], max(0.0, timeout_s))
        for s in ready:
            s.fill()

    def _wait(self, done, timeout_s, what):
        deadline = time.monotonic() + timeout_s
        while not done():
            left = deadline - time.monotonic()
            if left <= 0:
                raise SessionError(f"no {what} within {timeout_s:g} s (scenario "
                                   f"{self.scn['name']})")
            self._pump(left)

    # ------------------------------------------------------------------ the loop

    def run(self):
        """Runs the scenario; returns the record that trace.make_trace reads."""
        try:
            self.agents.append(ScriptedAgent(self.scn["agents"][0], self.host, self.agent_port))
            pacer = self.agents[0]
            self._wait(lambda: pacer.inbox, READ_TIMEOUT_S, "first percept")
            self.monitor = MonitorLog(self.host, self.monitor_port)
            while self._round(pacer):
                pass
            end = time.monotonic() + FINAL_DRAIN_S
            while time.monotonic() < end:
                self._pump(end - time.monotonic())
        except (AgentError, MonitorError) as e:
            raise SessionError(str(e))
        finally:
            for a in self.agents:
                a.close()
            if self.monitor:
                self.monitor.close()
        return self._record()

    def _round(self, pacer):
        """One cycle: percepts in, commands and replies out. False at the end."""
        self._wait(lambda: pacer.inbox, READ_TIMEOUT_S, f"percept for agent {pacer.name}")
        percept = pacer.take()
        rnd = pacer.count
        self.gs[pacer.name].append((rnd, percept))
        if self.cycle0 is not None and rnd - self.cycle0 >= self.scn["cycles"] + EXTRA_CYCLES:
            return False
        replies = []
        for agent in self.agents[1:]:
            replies += self._percepts_of(agent, percept.now, rnd)
        self._setup_step(rnd, percept)
        trainer, agent_extra = self._due(rnd)
        self.monitor.send(trainer)
        for agent, p in replies + [(pacer, percept)]:
            if agent is pacer:
                self._maybe_connect_next()
            # A new connection's late percepts get the script's reply only.
            extra, joints = agent_extra.get(agent.name, ([], {})) \
                if abs(p.now - percept.now) < 1e-6 else ([], {})
            agent.reply(p, extra, joints)
        return True

    def _percepts_of(self, agent, now, rnd):
        """[(agent, percept)] up to this round's: exactly one once the agent is in
        step with the pacer; a new connection's first ones may come late or not yet."""
        if agent.in_step:
            self._wait(lambda: agent.inbox, READ_TIMEOUT_S, f"percept for agent {agent.name}")
            p = agent.take()
            if abs(p.now - now) > 1e-6:
                raise SessionError(f"agent {agent.name} fell out of step (server time "
                                   f"{p.now} while the pacer is at {now})")
            self.gs[agent.name].append((rnd, p))
            return [(agent, p)]
        deadline = time.monotonic() + NEW_AGENT_WAIT_S
        while time.monotonic() < deadline and not agent.inbox:
            self._pump(deadline - time.monotonic())
        out = []
        # Once it has had a percept it has one every cycle: a late one means that
        # this cycle's is on its way.
        while agent.inbox or (out and out[-1][1].now < now - 1e-6):
            self._wait(lambda: agent.inbox, READ_TIMEOUT_S, f"percept for agent {agent.name}")
            p = agent.take()
            if p.now > now + 1e-6:
                raise SessionError(f"agent {agent.name} is a cycle ahead of the pacer")
            if abs(p.now - now) <= 1e-6:
                agent.in_step = True
                self.gs[agent.name].append((rnd, p))
            out.append((agent, p))
        return out

    def _maybe_connect_next(self):
        newest = self.agents[-1]
        if len(self.agents) < len(self.scn["agents"]) and newest.count == NEXT_AGENT_MESSAGE:
            self.agents.append(ScriptedAgent(self.scn["agents"][len(self.agents)], self.host,
                                             self.agent_port))
            time.sleep(ACCEPT_WAIT_S)

    def _setup_step(self, rnd, percept):
        """The probe once everything has settled; cycle 0 once the probe shows."""
        if self.cycle0 is not None:
            return
        if self.ready_round is None and len(self.agents) == len(self.scn["agents"]) and \
                self.agents[-1].count >= BEAM_MESSAGE + 2:
            self.ready_round = rnd
        if self.probe_round is not None and abs(percept.t - PROBE_T) < 1e-6:
            if rnd - self.probe_round not in (2, 3):
                raise SessionError(f"the probe {PROBE} showed {rnd - self.probe_round} cycles "
                                   "after it was sent (2 or 3 expected)")
            self.cycle0 = rnd + 2
        elif self.probe_round is not None and rnd - self.probe_round > 3:
            raise SessionError(f"the probe {PROBE} never showed in GS")

    def _due(self, rnd):
        """(trainer commands, {agent: (commands, joints)}) to send in round rnd: those
        of round rnd + 2."""
        if self.cycle0 is None:
            if self.ready_round is not None and self.probe_round is None and \
                    rnd >= self.ready_round + SETTLE_CYCLES:
                self.probe_round = rnd
                return [PROBE], {}
            return [], {}
        cycle = rnd + 2 - self.cycle0
        trainer = ["(time 0)"] if cycle == 0 else []
        per_agent = {}
        for event in self.events.get(cycle, []):
            trainer += event.get("trainer", [])
            if "agent" in event:
                commands, joints = per_agent.setdefault(event["agent"], ([], {}))
                commands += event.get("commands", [])
                joints.update(event.get("joints", {}))
        return trainer, per_agent

    # ------------------------------------------------------------------ result

    def _record(self):
        if self.cycle0 is None:
            raise SessionError("the setup did not finish (no cycle 0)")
        times = {rnd - self.cycle0: p.t for rnd, p in self.gs[self.scn["agents"][0]["name"]]}
        cycles = assign_cycles(self.monitor.entries, times)
        monitor = [dict(e, cycle=c) for e, c in zip(self.monitor.entries, cycles) if c is not None]
        if not monitor or monitor[-1]["cycle"] < self.scn["cycles"]:
            raise SessionError("the monitor stream ended before the scenario did")
        gs = {name: [(rnd - self.cycle0, p) for rnd, p in rows] for name, rows in self.gs.items()}
        return {"scenario": self.scn, "gs": gs, "monitor": monitor,
                "announced": {a.name: a.announced for a in self.agents},
                "messages": self.monitor.messages}
