"""rampart.synth, rampart.task.compile and rampart.task.synth: verdicts, strategies as plain data,
explanations, errors with their file and line."""

import copy
import gc
import json
import pickle
import weakref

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


def states_from_cli_json(path, variables, kind):
    """A strategy's states as synth() gives them, decoded independently from the CLI's slugs JSON
    (`rampart synth --strategy|--counterstrategy OUT.json`): bits named `x` (Boolean) or `x@0.lo.hi`,
    `x@1`, ... (an integer's offset from lo, least significant bit first)."""
    doc = json.loads(path.read_text())
    bits = []  # (variable name, bit position) per JSON bit
    for b in doc["variables"]:
        name, _, rest = b.partition("@")
        bits.append((name, int(rest.split(".")[0]) if rest else 0))
    states = []
    for i in range(len(doc["nodes"])):
        node = doc["nodes"][str(i)]
        offset = {v["name"]: 0 for v in variables}
        for (name, k), bit in zip(bits, node["state"]):
            offset[name] |= bit << k
        values = {v["name"]: bool(offset[v["name"]]) if v["kind"] == "boolean"
                  else v["lo"] + offset[v["name"]] for v in variables}
        st = {"id": i, "initial": node.get("initial", False), "values": values,
              "goal": node["rank"]}
        if kind == "environment":
            st.update(env_goal=node["env_goal"], rank=node["env_rank"],
                      system_stuck=node["system_stuck"])
        st["successors"] = node["trans"]
        states.append(st)
    return states


# realizable and unrealizable, Boolean and integer variables, .slugsin and .structuredslugs
STATE_SPECS = [COUNTER, CONFLICT, "counter-unrealizable",
               "tests/data/slugs/specs/firefighting.slugsin",
               "tests/data/slugs/specs/baby_network.slugsin",
               "tests/data/slugs/specs/water_reservoir.structuredslugs",
               "tests/data/slugs/specs/specification_debugging_examples_single_robot_scenario"
               ".structuredslugs",
               "tests/data/slugs/specs/specification_debugging_examples_section_3_2_errorneous_spec"
               ".structuredslugs"]


@pytest.mark.parametrize("spec", STATE_SPECS)
def test_the_states_read_are_the_cli_strategy(source, cli, tmp_path, spec):
    if spec == "counter-unrealizable":  # room 3 forbidden but to be visited: integers, unrealizable
        text = (source / COUNTER).read_text().replace("door -> room' = room\n",
                                                      "door -> room' = room\nroom != 3\n")
        spec = tmp_path / "counter-unrealizable.structuredslugs"
        spec.write_text(text)
    r = rampart.synth(source / spec, counterstrategy=True, explain=False)
    key, flag = ("strategy", "--strategy") if r["realizable"] else ("counterstrategy",
                                                                     "--counterstrategy")
    s = r[key]
    out = tmp_path / "s.json"
    cli("synth", source / spec, flag, out)
    expected = states_from_cli_json(out, s["variables"], s["kind"])
    states = list(s["states"])
    assert len(states) == len(s["states"]) == len(expected) > 0
    # the same keys in the same order, the same values of the same types (bool is not int)
    assert [[(k, type(v)) for k, v in st.items()] for st in states] == \
        [[(k, type(v)) for k, v in st.items()] for st in expected]
    assert repr(states) == repr(expected)
    assert [dict(st) for st in s["states"]] == expected


def test_the_states_are_a_sequence_read_from_the_result(source):
    r = rampart.synth(source / COUNTER)
    states = r["strategy"]["states"]
    n = len(states)
    assert isinstance(states, rampart.StrategyStates) and n > 10
    assert repr(states) == f"<rampart.StrategyStates: {n} states>"
    whole = list(states)
    assert [states[i] for i in range(n)] == whole  # iteration is indexing
    assert states[-1] == whole[-1] and states[-n] == whole[0]
    assert states[2:7:2] == whole[2:7:2] and states[::-1] == whole[::-1] and states[n:] == []
    assert states == whole and whole == states and not states != whole and states != whole[1:]
    assert states != "states" and whole[3] in states
    for bad in (n, -n - 1):
        with pytest.raises(IndexError):
            states[bad]
    with pytest.raises(TypeError, match="integers or slices"):
        states["0"]
    with pytest.raises(TypeError):
        rampart.StrategyStates()
    with pytest.raises(TypeError):
        states[0] = {}
    with pytest.raises(TypeError):
        hash(states)
    # each read makes a new dict, the script's own
    a = states[0]
    a["values"]["room"] = 99
    assert states[0] == whole[0] and states[0] is not states[0]
    # pickle and copy give the states as a list of dicts; json.dumps with default=list
    for c in (pickle.loads(pickle.dumps(r)), copy.deepcopy(r)):
        assert type(c["strategy"]["states"]) is list and c["strategy"]["states"] == whole
        assert c["strategy"]["initial"] == r["strategy"]["initial"]
    assert json.loads(json.dumps(r, default=list))["strategy"]["states"] == \
        json.loads(json.dumps(whole))
    with pytest.raises(TypeError, match="not JSON serializable"):
        json.dumps(r)
    # the dicts read stay valid when the result is gone, and reading leaves no reference cycle:
    # the sequence (and the C++ strategy it holds) is freed with the result's last reference
    first = states[0]
    gone = weakref.ref(states)
    del r, states
    gc.collect()
    assert gone() is None
    assert first == whole[0]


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
