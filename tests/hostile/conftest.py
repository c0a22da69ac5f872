"""What every hostile-input test of the CLI checks: ``dhkin ARGV`` is refused in one line."""

from __future__ import annotations

import pytest

from dhkin.cli import main


@pytest.fixture
def refused(capsys):
    """``refused(*argv)``: run ``dhkin ARGV`` in-process, check that it was refused (status 2,
    nothing on stdout, one line on stderr, no traceback) and return that line."""
    def check(*argv: str) -> str:
        try:
            code = main(list(argv))
        except SystemExit as stop:  # argparse's own refusals
            code = stop.code
        out, err = capsys.readouterr()
        assert code == 2 and out == "", (code, out, err)
        assert err.count("\n") == 1 and "Traceback" not in err, err
        return err
    return check
