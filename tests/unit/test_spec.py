"""The design spec (issue 20: one frozen spec in): checked when made, errors name its fields."""

from __future__ import annotations

import dataclasses
import math

import pytest

from stabilizer.errors import OptionError, SpecError
from stabilizer.pipelines.spec import DesignSpec, Goal


def test_defaults_and_the_goal_carries_its_band():
    spec = DesignSpec()
    assert spec.objective == "minimax" and spec.band == (0.8, 1.2) and spec.eta_star is None
    h = Goal.at(1.05)
    assert h.objective == "harmonic" and h.band == (1.05, 1.05) and h.eta_star == 1.05
    assert DesignSpec(goal=h).eta_star == 1.05
    assert Goal("rms").spectral and not Goal().spectral


def test_frozen_and_replace_checks_again():
    spec = DesignSpec(vary=["Q", "kappa", "Q"], Q_range=[0.9, 1.1])
    assert spec.vary == ("Q", "kappa") and spec.Q_range == (0.9, 1.1)  # normalised to tuples
    with pytest.raises(dataclasses.FrozenInstanceError):
        spec.starts = 8
    assert spec.replace(starts=8).starts == 8 and spec.starts == 4
    with pytest.raises(SpecError, match=r"DesignSpec\.starts"):
        spec.replace(starts=0)
    assert hash(spec) == hash(DesignSpec(vary=("Q", "kappa"), Q_range=(0.9, 1.1)))  # equal specs share work


@pytest.mark.parametrize("kwargs, field", [
    (dict(vary="Q,kappa"), "DesignSpec.vary"),
    (dict(vary=()), "DesignSpec.vary"),
    (dict(Q_range=(1.2, 0.9)), "DesignSpec.Q_range"),
    (dict(kappa_range=(0.1, math.nan)), "DesignSpec.kappa_range"),
    (dict(stroke_max_m=-1.0), "DesignSpec.stroke_max_m"),
    (dict(gm_loss_max=1.5), "DesignSpec.gm_loss_max"),
    (dict(roll_max_deg=True), "DesignSpec.roll_max_deg"),
    (dict(starts=2.5), "DesignSpec.starts"),
    (dict(goal="minimax"), "DesignSpec.goal"),
])
def test_bad_specs_name_the_field(kwargs, field):
    with pytest.raises(SpecError, match=field.replace(".", r"\.")) as info:
        DesignSpec(**kwargs)
    assert isinstance(info.value, ValueError) and isinstance(info.value, OptionError)


@pytest.mark.parametrize("kwargs, text", [
    (dict(objective="peak"), "valid are minimax"),
    (dict(objective="harmonic", band=(0.9, 1.1)), "one frequency"),
    (dict(band=(1.1, 1.1)), "η1 < η2"),
    (dict(band=(0.0, 1.1)), "0 < η1"),
    (dict(band=(0.8,)), "(lower, upper)"),
])
def test_bad_goals_name_the_field(kwargs, text):
    with pytest.raises(SpecError, match=r"Goal\.") as info:
        Goal(**kwargs)
    assert text in str(info.value)


def test_the_api_refuses_what_the_cli_refuses():
    """A Python user gets the same answer as the command line for a mass varied without a target, in the
    API's own terms (the spec's fields; the command line names its options)."""
    from stabilizer.models.ship import SHIP_I
    from stabilizer.pipelines.design import tune_parameters

    p = SHIP_I.params(eps=0.01, mu=0.02, alpha=0.5, kappa0=0.05, kappa=0.1, Q=1.0, inertia_ratio=30.0)
    with pytest.raises(SpecError, match=r"^DesignSpec\.vary: varying the absorber mass needs DesignSpec\.roll_max_deg "
                                         r"or DesignSpec\.gm_loss_max") as info:
        tune_parameters(SHIP_I, p, DesignSpec(vary=("Q", "kappa", "mu")))
    assert info.value.field == "vary" and "option" not in str(info.value) and "--" not in str(info.value)
    with pytest.raises(SpecError, match=r"^params\.eps: invalid value 0") as info:
        tune_parameters(SHIP_I, p.replace(eps=0.0), DesignSpec())
    assert info.value.field == "eps"


def test_the_command_line_keeps_its_option_messages(capsys):
    """The settings that cannot apply are named as the command line spells them, in the order it always
    checked them (the variables, then ε, then the start values)."""
    from stabilizer.cli import main

    code = main(["tune", "--system", "I", "--eps", "0.01", "--mu", "0.05", "--alpha", "0.5", "--vary", "fill"])
    err = capsys.readouterr().err
    assert code == 2 and "error: option --vary: fill is the knob of a tank as built" in err
    code = main(["tune", "--system", "I", "--eps", "0", "--mu", "0.05", "--alpha", "0.5", "--kappa0", "0.02"])
    err = capsys.readouterr().err
    assert code == 2 and "error: option --eps: invalid value 0: tuning needs an excitation ε > 0" in err
    code = main(["tune", "--system", "I", "--model", "ship", "--eps", "0.01", "--mu", "0.05", "--alpha", "0.5",
                 "--kappa0", "0.02", "--inertia-ratio", "30", "--vary", "Q,kappa,mu"])
    err = capsys.readouterr().err
    assert code == 2 and "error: option --vary: varying the absorber mass needs --roll-max or --gm-loss-max" in err


def test_parameter_mode_refuses_what_it_cannot_take():
    from stabilizer.models.system_i import SYSTEM_I
    from stabilizer.pipelines.design import check_parameter_tuning
    from stabilizer.waves.spectra import Seaway

    with pytest.raises(SpecError, match=r"DesignSpec\.sea.*Seaway") as info:
        check_parameter_tuning(SYSTEM_I, DesignSpec(goal=Goal("rms"), sea=Seaway("jonswap", 3.0, 9.0)))
    assert info.value.field == "sea"
    with pytest.raises(SpecError, match=r"DesignSpec\.stroke_max_m"):
        check_parameter_tuning(SYSTEM_I, DesignSpec(stroke_max_m=1.0))


def test_numpy_numbers_are_numbers_and_all_of_gm_is_refused():
    import numpy as np

    spec = DesignSpec(starts=np.int64(8), stroke_max_m=np.float64(1.5))
    assert spec.starts == 8 and type(spec.starts) is int and spec.stroke_max_m == 1.5
    with pytest.raises(SpecError, match=r"DesignSpec\.gm_loss_max.*exclusive"):
        DesignSpec(gm_loss_max=1.0)


def test_one_error_two_spellings():
    """A pipeline's error names its settings in its own terms; inside a command the same error spells the
    command line's options (stabilizer.options.spell, set by the command line), so no pipeline phrases an
    option; the error crosses to a worker process and back whole."""
    import pickle

    from stabilizer.errors import spelling
    from stabilizer.pipelines.study import StudySettings

    with pytest.raises(SpecError) as info:
        StudySettings(vary=("Q", "kappa", "mu")).check()
    exc = info.value
    assert str(exc).startswith("StudySettings.vary: a study that varies the mass needs StudySettings.gm_loss_max")
    with spelling("stabilizer.options:spell"):
        assert str(exc).startswith("option --vary: a study that varies the mass needs --gm-loss-max")
        with pytest.raises(SpecError) as info:
            StudySettings(mass_ratios=(0.01, 1.5)).check()
        assert str(info.value) == ("option --mass-ratios: invalid value 0.01,1.5: each μ must be from 1e-6 "
                                   "(below that an absorber has no effect) to below 1")
        unknown = SpecError("no such setting on the command line", field="not_an_option", owner="Somewhere")
        assert str(unknown) == "Somewhere.not_an_option: no such setting on the command line"
        within = exc.within("ships.csv: vessel 'a'")
        assert str(within).startswith("ships.csv: vessel 'a': option --vary: a study that varies the mass needs "
                                      "--gm-loss-max") and within.field == "vary"
    for e in (exc, exc.within("ships.csv: vessel 'a'")):
        back = pickle.loads(pickle.dumps(e))
        assert (back.reason, back.field, back.owner, back.where, str(back)) == (e.reason, e.field, e.owner, e.where,
                                                                                   str(e))


def test_every_option_a_setting_is_spelt_as_exists():
    """options.OPTIONS names only options the command line has (a misspelt one would send the user to an
    option that does not exist)."""
    from stabilizer.cli import build_parser
    from stabilizer.options import OPTIONS

    parser = build_parser()
    known = {s for action in parser._actions for s in action.option_strings}
    for sub in parser._subparsers._group_actions[0].choices.values():
        known |= {s for action in sub._actions for s in action.option_strings}
    for name, text in OPTIONS.items():
        for option in (w for w in text.split() if w.startswith("--")):
            assert option in known, (name, option)


def test_a_study_worker_names_the_settings_as_the_command_does(tmp_path):
    """A message made in a worker process is spelt as in the process that submitted the work (the
    command line's options there; the API's words for a library user), whatever the executor."""
    from stabilizer.io import read_vessels
    from stabilizer.pipelines.study import StudySettings
    from stabilizer.pipelines.study.cases import plan_cases
    from stabilizer.pipelines.study.compute import run_batch

    rows = read_vessels("examples/trawler_utube_two_loadings.csv")
    (case,) = plan_cases(rows[:1], [2], StudySettings(model="paper"), "test")
    (_, (api,), _), = run_batch([case])
    (_, (cli,), _), = run_batch([case], "stabilizer.options:spell")
    assert api["status"] == cli["status"] == "failed"
    assert "drop family='paper'" in api["message"] and "drop --model paper" in cli["message"]
