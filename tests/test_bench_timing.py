"""pure_jax.bench.run's timing in turns: the order of calls, and the round-by-round ratio; pure_jax.bench.sharding's
one-core hold."""
import os

import pytest

from pure_jax.bench import sharding
from pure_jax.bench.run import Timed, _paired_ratio_median, _time_in_turns


def test_programs_are_called_in_turns_after_one_untimed_call_each():
    calls = []
    programs = {name: (lambda n=name: calls.append(n) or n, ()) for name in ("a", "b")}
    timed = _time_in_turns(programs, rounds=3)
    assert calls == ["a", "b"] * 4           # one untimed call each, then 3 rounds in turns
    assert [len(timed[k].samples) for k in "ab"] == [3, 3]
    assert timed["a"].output == "a" and timed["a"].best == min(timed["a"].samples)


def test_paired_median_takes_each_rounds_ratio():
    # each program's best call fell in another round: best over best pairs them anyway
    num = Timed(output=None, samples=[2.0, 3.0, 3.0])
    den = Timed(output=None, samples=[1.0, 0.75, 1.0])
    assert abs(_paired_ratio_median(num, den) - 3.0) < 1e-12    # round ratios 2, 4, 3
    assert abs(num.best / den.best - 8.0 / 3.0) < 1e-12


@pytest.mark.skipif(not sharding.can_pin(), reason="needs Linux thread affinity and two CPUs")
def test_one_core_holds_every_thread_to_one_cpu_and_gives_theirs_back():
    import threading
    started, stop = threading.Event(), threading.Event()
    worker = threading.Thread(target=lambda: (started.set(), stop.wait()))
    worker.start()
    started.wait()
    try:
        tids = [int(t) for t in os.listdir("/proc/self/task")]
        before = {t: os.sched_getaffinity(t) for t in tids}
        cpu = max(os.sched_getaffinity(0))
        with sharding.one_core(cpu):
            assert {t: os.sched_getaffinity(t) for t in tids} == {t: {cpu} for t in tids}
            # a thread started inside inherits the one CPU
            seen = []
            inner = threading.Thread(target=lambda: seen.append(os.sched_getaffinity(0)))
            inner.start()
            inner.join()
            assert seen == [{cpu}]
        assert {t: os.sched_getaffinity(t) for t in tids} == before
    finally:
        stop.set()
        worker.join()
