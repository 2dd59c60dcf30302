"""stride.Config: built from a file, a dict or text, changed by key, written back; every value
checked by the key table, with the same errors as the command line's."""

import copy
import math
import pickle

import numpy as np
import pytest

import stride


def test_the_defaults_are_the_papers_reference_problem():
    c = stride.Config()
    d = c.to_dict()
    assert d["problem"]["N"] == 200
    assert d["problem"]["T"] == 6.0
    assert d["problem"]["distance"] == 3.0
    assert c.backend == "ipopt" and c.strategy == "single"


def test_a_yaml_file_round_trips_through_its_text(examples):
    c = stride.Config.from_yaml(str(examples / "steep-slope-two-stage.yaml"))
    assert c.strategy == "two-stage"
    again = stride.Config.from_text(c.to_yaml())
    assert again == c
    assert again.to_yaml() == c.to_yaml()


def test_a_file_read_with_overrides_is_the_file_then_the_overrides(examples):
    path = str(examples / "reference.yaml")
    c = stride.Config.from_yaml(path, {"problem.N": 60, "problem.slope": 0.05})
    d = c.to_dict()["problem"]
    assert d["N"] == 60 and d["slope"] == 0.05
    assert c.path == path


def test_a_dict_gives_the_same_configuration_as_its_yaml():
    data = {"problem": {"N": 50, "slope": 0.1, "contact": {"kappa": 5000.0}},
            "strategy": {"type": "two-stage"}}
    c = stride.Config(data)
    text = stride.Config.from_text(
        "problem: {N: 50, slope: 0.1, contact: {kappa: 5000}}\nstrategy: {type: two-stage}\n")
    assert c == text
    assert stride.Config.from_dict(data) == c


def test_set_changes_one_key_and_chains():
    c = stride.Config()
    assert c.set("problem.N", 100).set("solver.ipopt.tol", 1e-9) is c
    d = c.to_dict()
    assert d["problem"]["N"] == 100
    assert d["solver"]["ipopt"]["tol"] == 1e-9


def test_values_of_every_python_kind_are_taken():
    c = stride.Config()
    c.set("problem.q_initial", np.array([0.0, 0.1, -0.2]))  # a numpy array
    c.set("problem.N", np.int64(30))  # a numpy integer
    c.set("problem.q_upper", [math.inf, 3.0, 3.0])  # infinities
    c.set("solver.ipopt.mu_strategy", "adaptive")
    d = c.to_dict()["problem"]
    assert d["q_initial"] == [0.0, 0.1, -0.2]
    assert d["N"] == 30
    assert d["q_upper"][0] == math.inf


def test_with_returns_a_changed_copy():
    c = stride.Config()
    d = c.with_({"problem.N": 80})
    assert d.to_dict()["problem"]["N"] == 80
    assert c.to_dict()["problem"]["N"] == 200


@pytest.mark.parametrize("key, value, allowed", [
    ("problem.N", -3, "an integer"),
    ("problem.slope", "steep", "a number"),
    ("strategy.type", "fastest", "single, two-stage, continuation, auto or race"),
    ("solver.backend", "snopt", "ipopt"),
])
def test_a_bad_value_raises_config_error_naming_the_key(key, value, allowed):
    c = stride.Config()
    before = c.to_yaml()
    with pytest.raises(stride.ConfigError) as e:
        c.set(key, value)
    assert e.value.key == key
    assert str(value) in e.value.value
    assert allowed in e.value.allowed
    assert key in str(e.value)
    assert c.to_yaml() == before  # unchanged


def test_an_unknown_key_is_named():
    with pytest.raises(stride.ConfigError) as e:
        stride.Config({"problem": {"NN": 3}})
    assert "problem.NN" in str(e.value)


def test_a_config_error_is_a_value_error_and_pickles():
    with pytest.raises(ValueError) as e:
        stride.Config().set("problem.N", 0)
    again = pickle.loads(pickle.dumps(e.value))
    assert isinstance(again, stride.ConfigError)
    assert again.key == "problem.N" and str(again) == str(e.value)


def test_a_missing_file_is_a_config_error():
    with pytest.raises(stride.ConfigError) as e:
        stride.Config.from_yaml("/nonexistent/stride.yaml")
    assert e.value.key == "config"


def test_a_value_of_no_yaml_kind_is_a_type_error_naming_the_key():
    with pytest.raises(TypeError, match="problem.N"):
        stride.Config().set("problem.N", object())


def test_a_config_is_not_equal_to_other_things():
    assert stride.Config() != 3 and stride.Config() != "problem: {}"


def test_configs_pickle_and_copy(examples):
    c = stride.Config.from_yaml(str(examples / "hopper.yaml"))
    for again in (pickle.loads(pickle.dumps(c)), copy.copy(c), copy.deepcopy(c)):
        assert again == c
        assert again.path == c.path
