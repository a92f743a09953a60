"""The command line: evaluate, the Table 3 print-out, and errors."""
import json
import subprocess
import sys

import pytest

from robusthunt import cli


def run(*args):
    return subprocess.run([sys.executable, "-m", "robusthunt", *args], capture_output=True, text=True, timeout=600)


def test_evaluate_set_json_equals_parameters_json():
    a = run("evaluate", "--set", "s1", "--json")
    b = run("evaluate", "--kpx", "88.4", "--kpy", "5.92", "--csx", "4009", "--csy", "43.6",
            "--kncsx", "6.67", "--kncsy", "15.4", "--json")
    assert a.returncode == 0 and b.returncode == 0, a.stderr + b.stderr
    ja, jb = json.loads(a.stdout), json.loads(b.stdout)
    assert ja == jb
    assert set(ja["indices"]) == {"zeta_low", "zeta_norm", "std_par", "std_lambda"}
    assert ja["critical_speed"]["0.30"]["hunting_kmh"] > 0


@pytest.mark.parametrize("args, words", [
    (["evaluate", "--set", "s9"], "unknown set"),
    (["evaluate", "--kpx", "abc"], "invalid float"),
    (["evaluate", "--kpx", "10"], "missing --kpy"),
    (["evaluate", "--kpx", "88.4", "--kpy", "-5", "--csx", "4009", "--csy", "43.6", "--kncsx", "6.67", "--kncsy",
      "15.4"], "--kpy"),
    (["evaluate", "--set", "s1", "--vehicle", "/nonexistent.toml"], "/nonexistent.toml"),
    (["frobnicate"], "invalid choice"),
])
def test_bad_arguments_one_line_exit_2(capsys, args, words):
    assert cli.main(args) == 2
    err = capsys.readouterr().err
    assert words in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_table3_print_out(capsys):
    assert cli.main(["evaluate", "--table3"]) == 0
    out = capsys.readouterr().out
    for s in ("s1", "s6", "paper", "ours", "difference", "zeta_low", "std_lambda"):
        assert s in out


@pytest.mark.parametrize("model", ["physical", "identified"])
def test_identify_reads_the_models_own_result(capsys, model):
    """``--model M identify`` reports M's identification (its stored result, key checked), not another's."""
    from robusthunt import paths
    stored = json.loads((paths.generated(model) / "identification.json").read_text(encoding="utf-8"))
    assert cli.main(["--model", model, "identify"]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert first.startswith(f"identification {stored['key']} ({stored['n_combinations']} combinations")


def test_identify_refuses_a_model_that_is_not_identified(capsys):
    assert cli.main(["--model", "handbook", "identify"]) == 2
    err = capsys.readouterr().err
    assert "handbook" in err and "not an identified model" in err and len(err.strip().splitlines()) == 1
