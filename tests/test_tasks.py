"""tasks.py, the README's two quick-start commands: help exits 0, serve takes --host and --port."""

import pytest

import tasks


@pytest.mark.parametrize("argument", ["help", "--help", "-h"])
def test_help_exits_zero(argument, capsys):
    assert tasks.main([argument]) == 0
    assert "tasks.py serve" in capsys.readouterr().out


def test_an_unknown_task_exits_two(capsys):
    assert tasks.main(["bogus"]) == 2


def test_serve_binds_the_given_host_and_port():
    command, environment = tasks.serve_command(["--host", "0.0.0.0", "--port", "9001"])
    assert command[-2:] == ["-m", "service"]
    assert environment["ROTOR_HOST"] == "0.0.0.0" and environment["ROTOR_PORT"] == "9001"


def test_serve_refuses_a_port_that_is_not_a_number():
    with pytest.raises(SystemExit):
        tasks.serve_command(["--port", "eighty"])
