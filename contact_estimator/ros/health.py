"""The estimator's diagnostics rules (ROS-free): the level of its /diagnostics status, and why.

Levels of diagnostic_msgs/DiagnosticStatus; the level is that of the first rule that holds, and the
message joins the notes of every rule that holds:

  ERROR (2)  no model or no material: the reason (every input is dropped as no_model / no_material).
             Observer mode, `error_periods` > 0: no measured state, or no applied force, for
             `error_periods` / `expected_rate` seconds (the observer restarts from the next sample).
  STALE (3)  `expected_rate` > 0 and no input for `stale_periods` / `expected_rate` seconds: since the
             last input, or since the node started (was activated) when none came yet. Measured in
             the node's clock (simulated time under use_sim_time); when that clock itself stops (no
             /clock), in steady time, so a replay that ended is STALE too.
  WARN (1)   any of: input dropped since the last status (counts by reason); an explicit descriptor
             still incomplete; input rate < `min_rate_ratio` x `expected_rate` (judged once input
             has come for `RATE_JUDGED_AFTER_S`); model mismatch: the recent normalised RMS error
             |measured - predicted| / |measured| of a channel (over the last `MISMATCH_WINDOW`
             estimates, judged from `MISMATCH_MIN_SAMPLES` on) above `mismatch_warn`; a publisher
             of an input topic whose QoS is incompatible (no message of it arrives); observer mode:
             model mismatch: the normalised innovation squared summed over the last `nis_window` s
             outside its two-sided chi-square band (alpha `nis_alpha`, dof = the scalar measurements
             in the window) at the newest estimate (observer/nis.py NISMonitor).
  OK (0)     'estimating (R Hz)'.

`expected_rate` 0 turns the rate and staleness rules off (event-driven input); `mismatch_warn` 0
turns the mismatch rule off.
"""
import math
from dataclasses import dataclass, field
from typing import Mapping, Optional, Sequence, Tuple

OK, WARN, ERROR, STALE = 0, 1, 2, 3          # diagnostic_msgs/DiagnosticStatus levels
LEVEL_NAMES = {OK: 'OK', WARN: 'WARN', ERROR: 'ERROR', STALE: 'STALE'}
RATE_JUDGED_AFTER_S = 1.0
MISMATCH_WINDOW = 200
MISMATCH_MIN_SAMPLES = 50
CHANNELS = ('delta', 'v', 'z')


@dataclass(frozen=True)
class HealthRules:
    """The thresholds of the rules (the estimator's parameters of the same names)."""
    expected_rate: float = 100.0
    stale_periods: float = 50.0
    min_rate_ratio: float = 0.8
    mismatch_warn: float = 0.4
    error_periods: float = 0.0          # observer mode: ERROR after this many periods without input (0: off)

    def __post_init__(self):
        checks = (('expected_rate', self.expected_rate >= 0), ('stale_periods', self.stale_periods > 0),
                  ('min_rate_ratio', 0 <= self.min_rate_ratio <= 1), ('mismatch_warn', self.mismatch_warn >= 0),
                  ('error_periods', self.error_periods >= 0))
        for name, ok in checks:
            value = getattr(self, name)
            if not (math.isfinite(value) and ok):
                bound = {'expected_rate': '>= 0', 'stale_periods': '> 0', 'min_rate_ratio': 'in [0, 1]',
                         'mismatch_warn': '>= 0', 'error_periods': '>= 0'}[name]
                raise ValueError(f'parameter {name} must be finite and {bound}, got {value!r}')

    @property
    def error_after_s(self) -> float:
        """Seconds without input after which the status is ERROR (inf: rule off)."""
        if self.expected_rate > 0 and self.error_periods > 0:
            return self.error_periods / self.expected_rate
        return math.inf

    @property
    def stale_after_s(self) -> float:
        """Seconds without input after which the status is STALE (inf: rule off)."""
        return self.stale_periods / self.expected_rate if self.expected_rate > 0 else math.inf


class InputWatch:
    """When input last came, in the node's clock and in steady time, and whether that clock moves."""

    def __init__(self, clock_s: float, steady_s: float):
        self.restart(clock_s, steady_s)

    def restart(self, clock_s: float, steady_s: float) -> None:
        """Count silence from now (node start, activation)."""
        self.last_clock, self.last_steady = clock_s, steady_s
        self.clock_seen, self.clock_moved_at = clock_s, steady_s
        self.inputs = 0

    def tick(self, clock_s: float, steady_s: float) -> None:
        self.last_clock, self.last_steady = clock_s, steady_s
        self.inputs += 1

    def silence(self, clock_s: float, steady_s: float) -> float:
        """Seconds without input: in the node's clock, or in steady time for as long as that clock
        has not moved (seen at the calls of this method)."""
        if clock_s != self.clock_seen:
            self.clock_seen, self.clock_moved_at = clock_s, steady_s
        frozen = steady_s - self.clock_moved_at
        return max(clock_s - self.last_clock, min(steady_s - self.last_steady, frozen), 0.0)

    def clock_stopped_s(self, steady_s: float) -> float:
        return steady_s - self.clock_moved_at


@dataclass
class Observation:
    """What the node saw since the last status."""
    error: str = ''                                  # no model / no material: the reason
    pending: str = ''                                # explicit descriptor incomplete
    new_drops: Mapping[str, int] = field(default_factory=dict)
    rate_hz: float = 0.0
    input_span_s: float = 0.0                        # how long the rate window has held input
    silence_s: float = 0.0
    input_topic: str = ''
    publishers: int = -1                             # on the input topic (-1: unknown)
    clock_stopped_s: float = 0.0                     # sim time only: how long /clock has not moved
    nrms: Sequence[float] = ()                       # recent normalised RMS error per channel
    nrms_samples: int = 0
    incompatible: Mapping[str, str] = field(default_factory=dict)   # topic -> QoS policy
    force_topic: str = ''                            # observer mode: the applied-force input
    force_silence_s: float = 0.0
    nis: Optional[Tuple[float, int, float, float, float]] = None   # (sum, dof, lo, hi, window s) when out of band


def _silence_error(rules: HealthRules, obs: Observation) -> str:
    after = rules.error_after_s
    silent = [(topic, s) for topic, s in ((obs.input_topic, obs.silence_s), (obs.force_topic, obs.force_silence_s))
              if topic and s >= after]
    if not silent:
        return ''
    return ('no input on ' + ', '.join(f'{topic} for {s:.1f} s' for topic, s in silent)
            + f' (ERROR after {after:g} s = error_periods / expected_rate; the observer restarts from the '
              f'next sample)')


def _stale_note(rules: HealthRules, obs: Observation) -> str:
    if obs.silence_s < rules.stale_after_s:
        return ''
    note = (f'no input on {obs.input_topic} for {obs.silence_s:.1f} s (expected {rules.expected_rate:g} Hz, '
            f'stale after {rules.stale_after_s:g} s)')
    if obs.publishers >= 0:
        note += f'; {obs.publishers} publisher(s) on it'
    if obs.clock_stopped_s >= rules.stale_after_s:
        note += f'; simulated time stopped {obs.clock_stopped_s:.1f} s ago (no /clock)'
    return note


def _warn_notes(rules: HealthRules, obs: Observation) -> list:
    notes = []
    drops = {r: n for r, n in obs.new_drops.items() if n}
    if drops:
        notes.append('dropped input: ' + ', '.join(f'{r}={n}' for r, n in drops.items()))
    if obs.pending:
        notes.append(obs.pending)
    floor = rules.min_rate_ratio * rules.expected_rate
    if rules.expected_rate > 0 and obs.input_span_s >= RATE_JUDGED_AFTER_S and obs.rate_hz < floor:
        notes.append(f'input rate {obs.rate_hz:.1f} Hz < {floor:g} Hz ({rules.min_rate_ratio:g} x expected '
                     f'{rules.expected_rate:g} Hz)')
    if rules.mismatch_warn > 0 and obs.nrms_samples >= MISMATCH_MIN_SAMPLES:
        high = [f'{name}={value:.2f}' for name, value in zip(CHANNELS, obs.nrms)
                if math.isfinite(value) and value > rules.mismatch_warn]
        if high:
            notes.append(f'model mismatch: recent normalised RMS error {", ".join(high)} > '
                         f'{rules.mismatch_warn:g} (last {obs.nrms_samples} estimates)')
    if obs.nis is not None:
        total, dof, lo, hi, window = obs.nis
        notes.append(f'model mismatch: normalised innovation squared {total:.1f} over the last {window:g} s '
                     f'(dof {dof}) outside its chi-square band [{lo:.1f}, {hi:.1f}]')
    for topic, policy in sorted(obs.incompatible.items()):
        notes.append(f'a publisher of {topic} offers incompatible QoS ({policy}): its messages do not '
                     f'arrive (see qos_overrides.{topic}.subscription.*)')
    return notes


def assess(rules: HealthRules, obs: Observation) -> Tuple[int, str]:
    """(level, message) of a diagnostics status (the module docstring has the rules)."""
    stale = _stale_note(rules, obs)
    notes = _warn_notes(rules, obs)
    if obs.error:
        return ERROR, '; '.join([obs.error] + ([stale] if stale else []) + notes)
    silent = _silence_error(rules, obs)
    if silent:
        return ERROR, '; '.join([silent] + notes)
    if stale:
        return STALE, '; '.join([stale] + notes)
    if notes:
        return WARN, '; '.join(notes)
    return OK, f'estimating ({obs.rate_hz:.1f} Hz)'
