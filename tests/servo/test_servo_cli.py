"""``pickplace servo`` on the command line: bad input (one line, exit 2) and a failed run (exit 1)."""

import yaml

from pickplace.cli import main


def _one_line_error(capsys, argv, *needles):
    rc = main(argv)
    err = capsys.readouterr().err.strip()
    assert rc == 2, err
    assert err.count("\n") == 0 and err.startswith("pickplace: error:")
    for n in needles:
        assert n in err
    return err


def test_unknown_target(tmp_path, capsys):
    _one_line_error(
        capsys, ["servo", "--target", "teapot", "--out", str(tmp_path / "o")], "--target", "teapot", "red_box"
    )
    assert not (tmp_path / "o").exists()


def test_bad_law(tmp_path, capsys):
    _one_line_error(
        capsys, ["servo", "--target", "red_box", "--law", "pd", "--out", str(tmp_path / "o")], "--law", "pid"
    )


def test_gains_that_do_not_parse(tmp_path, capsys):
    _one_line_error(
        capsys,
        ["servo", "--target", "red_box", "--gains", "kp=fast", "--out", str(tmp_path / "o")],
        "--gains",
        "kp",
    )
    _one_line_error(
        capsys,
        ["servo", "--target", "red_box", "--gains", "ki=1", "--out", str(tmp_path / "o")],
        "--gains",
        "not used by the P law",
    )


def test_bad_start_and_tolerance(tmp_path, capsys):
    _one_line_error(
        capsys, ["servo", "--target", "red_box", "--start", "1,2", "--out", str(tmp_path / "o")], "6 joints"
    )
    _one_line_error(
        capsys, ["servo", "--target", "red_box", "--tol-mm", "0", "--out", str(tmp_path / "o")], "--tol-mm"
    )


def test_a_run_that_does_not_converge_writes_diagnostics_and_keeps_an_earlier_result(tmp_path, capsys):
    out = tmp_path / "o"
    argv = ["servo", "--target", "red_box", "--start", "near", "--max-steps", "1", "--image-scale", "0.5"]
    argv += ["--out", str(out)]
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert "check failed" in err and "did not converge" in err
    s = yaml.safe_load((out / "summary.yaml").read_text())
    assert s["converged"] is False and s["reason"] == "max_steps" and s["steps"] == 1
    before = (out / "summary.yaml").read_bytes()
    assert main(argv) == 1
    assert (out / "summary.yaml").read_bytes() == before  # the earlier run is untouched
    assert yaml.safe_load((tmp_path / "o.failed" / "summary.yaml").read_text())["converged"] is False
