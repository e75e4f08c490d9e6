"""Progress lines of a long loop: rate, percentage, time left, and both the log and the terminal."""

from __future__ import annotations

import io
import sys

import pytest

from repro.progress import Progress, job_label


class FakeClock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


def test_lines_come_at_the_configured_rate_with_the_time_left(monkeypatch):
    log = io.StringIO()
    monkeypatch.setattr(sys, "stderr", log)
    clock = FakeClock()
    bar = Progress("64 members over 16 h", 400, every=10.0, clock=clock)
    assert bar.update(0).endswith("0 % (0/400 steps), 0 s")
    clock.now += 5.0
    assert bar.update(100) is None  # 5 s after the last line
    clock.now += 5.0
    line = bar.update(100)
    assert "25 % (100/400 steps), 10 s, about 30 s left" in line
    clock.now += 170.0
    assert bar.update(400).endswith("100 % (400/400 steps), 3 min 00 s, done")
    assert log.getvalue().count("\n") == 3


def test_a_jobs_lines_carry_its_label_and_reach_the_terminal_too(monkeypatch):
    log, terminal = io.StringIO(), io.StringIO()
    monkeypatch.setattr(sys, "stderr", log)
    monkeypatch.setattr(sys, "__stderr__", terminal)
    with job_label("ch2_case[case=main]"):
        Progress("solves", 3, unit="solves", clock=FakeClock()).update(3)
    assert log.getvalue() == terminal.getvalue()
    assert log.getvalue().startswith("ch2_case[case=main]: solves: 100 % (3/3 solves)")
    Progress("after", 1, clock=FakeClock()).update(1)
    assert terminal.getvalue().splitlines()[-1].startswith("after:")


@pytest.mark.parametrize("total, every", [(0, 1.0), (-3, 1.0), (5, -1.0)])
def test_bad_arguments_are_named(total, every):
    with pytest.raises(ValueError, match="total|every"):
        Progress("x", total, every=every)


@pytest.mark.parametrize("done", [-1, 4])
def test_a_count_outside_the_loop_is_refused(done):
    with pytest.raises(ValueError, match="done must be between 0 and total=3"):
        Progress("x", 3, clock=FakeClock()).update(done)


def test_logged_names_the_job_times_its_start_up_and_its_work(tmp_path, monkeypatch):
    """A job's log: the package folder, the start-up time, progress lines with the job's label, the work time."""
    from types import SimpleNamespace

    from repro.workflow import logged

    terminal = io.StringIO()
    monkeypatch.setattr(sys, "__stderr__", terminal)
    log = tmp_path / "job.log"
    smk = SimpleNamespace(log=[str(log)], rule="ch2_sweep_point", wildcards={"sweep": "interval", "index": "3"})
    with logged(smk):
        Progress("members", 2, clock=FakeClock()).update(2)
    lines = log.read_text(encoding="utf-8").splitlines()
    assert lines[0].startswith("repro: ") and lines[1].startswith("start-up: ") and lines[-1].startswith("work: ")
    assert lines[2].startswith("ch2_sweep_point[sweep=interval,index=3]: members: 100 %")
    assert terminal.getvalue() == lines[2] + "\n"
