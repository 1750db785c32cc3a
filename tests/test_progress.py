"""Progress lines of long jobs: at most one per interval, the first and the last always."""

import logging

from vsoil.study.progress import progress_logger


def test_progress_logger_rate_limits_and_reports_completion(caplog):
    now = [0.0]
    progress = progress_logger("job", interval=10.0, clock=lambda: now[0])
    with caplog.at_level(logging.INFO, logger="vsoil"):
        for i in range(101):           # 100 calls over 50 s: one line every 10 s
            now[0] = 0.5 * i
            progress(i / 100)
    lines = [r.getMessage() for r in caplog.records]
    assert len(lines) == 6, lines   # t = 0, 10, 20, 30, 40 and the completion at 50 s
    assert lines[0].startswith("job:   0 %")
    assert lines[-1].startswith("job: 100 %")
    assert all("elapsed" in line for line in lines)
