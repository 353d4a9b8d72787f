"""rampart.synth, rampart.task.compile and rampart.task.synth: verdicts, strategies as plain data,
explanations, errors with their file and line."""

import pytest

import rampart

COUNTER = "tests/data/synth/counter.structuredslugs"  # realizable
CONFLICT = "tests/data/synth/conflict.structuredslugs"  # unrealizable: answer every request, never twice


def check_strategy_shape(s):
    n = len(s["states"])
    assert n > 0 and s["initial"]
    names = [v["name"] for v in s["variables"]]
    for i, st in enumerate(s["states"]):
        assert st["id"] == i
        assert list(st["values"]) == names
        assert all(0 <= j < n for j in st["successors"])
    assert [st["id"] for st in s["states"] if st["initial"]] == s["initial"]


def test_a_realizable_spec_gives_its_strategy(source, cli, tmp_path):
    r = rampart.synth(source / COUNTER, check=True)
    assert r["verdict"] == "realizable" and r["realizable"] is True and r["checked"]
    assert r["explanation"] is None and r["counterstrategy"] is None
    s = r["strategy"]
    assert s["kind"] == "system" and not s["truncated"]
    check_strategy_shape(s)
    kinds = {v["name"]: v["kind"] for v in s["variables"]}
    for st in s["states"]:
        for name, value in st["values"].items():
            assert isinstance(value, bool) == (kinds[name] == "boolean")
    assert cli("synth", COUNTER).splitlines()[0] == "realizable"
    # the CLI's strategy file (.aut) has as many states
    out = tmp_path / "s.aut"
    cli("synth", COUNTER, "--strategy", out)
    assert out.read_text().count("State ") == len(s["states"])


def test_an_unrealizable_spec_is_explained(source):
    r = rampart.synth(source / CONFLICT, counterstrategy=True)
    assert r["verdict"] == "unrealizable" and r["realizable"] is False
    assert r["strategy"] is None
    assert r["counterstrategy"]["kind"] == "environment"
    check_strategy_shape(r["counterstrategy"])
    assert "req -> next(grant)" in r["explanation"]
    assert [(c["section"], c["line"], c["text"]) for c in r["core"]] == [
        ("SYS_TRANS", 17, "req -> next(grant)"), ("SYS_TRANS", 18, "grant -> !next(grant)")]
    assert r["minimal"] is True
    quiet = rampart.synth(source / CONFLICT, explain=False)
    assert quiet["explanation"] is None and quiet["core"] == []


def test_bad_specs_raise_with_file_line_and_column(tmp_path):
    bad = tmp_path / "bad.structuredslugs"
    bad.write_text("[INPUT]\nx: 0...3\n[ENV_INIT]\nx = 9\n")
    with pytest.raises(rampart.InputError) as e:
        rampart.synth(bad)
    assert (e.value.file, e.value.line, e.value.column) == (str(bad), 4, 5)
    assert e.value.message == "9 is out of the range 0...3 of 'x'"
    assert str(e.value) == f"{bad}:4:5: {e.value.message}"
    with pytest.raises(rampart.InputError) as e:
        rampart.synth(tmp_path / "missing.slugsin")
    assert e.value.file == str(tmp_path / "missing.slugsin")
    with pytest.raises(rampart.InputError, match="semantics"):
        rampart.synth(bad, semantics="lenient")


def test_task_compile_lists_the_propositions_as_the_cli(source, cli, tmp_path):
    t = rampart.task.compile(source / "data/tasks/experiment1.task")
    text = cli("task", "compile", "data/tasks/experiment1.task")
    assert "actions: " + ", ".join(t["actions"]) in text
    assert "sensors: " + ", ".join(t["sensors"]) in text
    assert "open_drawer" in t["actions"] and t["forbidden_actions"] == []
    assert sum(t["formulas"].values()) > 0
    assert t["slugsin"].startswith("[INPUT]")
    # the .structuredslugs text is a specification synth reads back, with the same verdict
    spec = tmp_path / "experiment1.structuredslugs"
    spec.write_text(t["structuredslugs"])
    assert rampart.synth(spec, semantics="robotics")["realizable"]


def test_task_synth_gives_the_controller(source, cli):
    import rampart.task as task_module

    assert task_module.synth is rampart.task.synth
    r = task_module.synth(source / "data/tasks/experiment1.task")
    assert r["verdict"] == "realizable" and r["semantics"] == "robotics"
    check_strategy_shape(r["strategy"])
    text = cli("task", "synth", "data/tasks/experiment1.task")
    assert text.splitlines()[0] == "realizable"
    assert f"controller: {len(r['strategy']['states'])} states" in text


def test_a_bad_task_names_its_line(tmp_path):
    bad = tmp_path / "bad.task"
    bad.write_text("sensors: door\nactions: open\nalways open implies nowhere\n")
    with pytest.raises(rampart.InputError) as e:
        rampart.task.compile(bad)
    assert e.value.file == str(bad) and e.value.line == 3
