"""The maintainers' side commands (``python -m robusthunt.cli.NAME``) share one error path."""
import importlib

import pytest

SIDE = ("shipped", "computed", "rendered", "outputs", "readme", "population", "eigen_check", "rerun", "readings",
        "rule_derivation")


@pytest.mark.parametrize("name", SIDE)
def test_a_bad_argument_is_one_line_and_exit_2(capsys, name):
    mod = importlib.import_module(f"robusthunt.cli.{name}")
    assert mod.main(["--no-such-option"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert err[0].startswith(f"python -m robusthunt.cli.{name}: error:")
    assert "--no-such-option" in err[0] or "arguments are required" in err[0]


@pytest.mark.parametrize("name", SIDE)
def test_help_describes_the_command(capsys, name):
    mod = importlib.import_module(f"robusthunt.cli.{name}")
    with pytest.raises(SystemExit) as exc:
        mod.main(["--help"])
    assert exc.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith(f"usage: python -m robusthunt.cli.{name}")


def test_population_check_refuses_an_unknown_model(capsys):
    from robusthunt.cli import population
    assert population.main(["check", "nonesuch"]) == 2
    err = capsys.readouterr().err
    assert "invalid choice: 'nonesuch'" in err and len(err.strip().splitlines()) == 1


def test_an_os_error_in_the_body_is_one_line_with_the_resume_command(capsys, monkeypatch, tmp_path):
    from robusthunt.cli import readme as cli

    def fail():
        raise PermissionError(13, "Permission denied", str(tmp_path / "README.md"))

    monkeypatch.setattr(cli.readme, "update", fail)
    assert cli.main([]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(tmp_path / "README.md") in err[0]
    assert err[0].endswith("python -m robusthunt.cli.readme")
