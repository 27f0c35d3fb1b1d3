"""msk against the same references as the C++ tests, and bit for bit against the C++ tools."""

import json
import csv

import numpy as np
import pytest

import msk
from conftest import source

ARM26 = source("models/arm26/arm26.osim")
MOBL = source("models/mobl_arms/MOBL_ARMS_41.osim")
TUTORIAL = source("data/arm26_tutorial")


def test_model_load_info_and_coordinates():
    m = msk.Model.load(MOBL)
    assert m.num_coordinates == len(m.coordinate_names) == len(m.coordinates)
    assert "elbow_flexion" in m.independent_coordinates
    elbow = m.coordinates[m.coordinate_names.index("elbow_flexion")]
    assert elbow.motion_type == "Rotational"
    assert elbow.range[0] < elbow.range[1]
    assert len(m.muscle_names) == 50
    assert m.info(MOBL).startswith("model ")


def test_bad_model_is_a_parse_error_with_the_file(tmp_path):
    bad = tmp_path / "bad.osim"
    bad.write_text("<OpenSimDocument Version='40000'><Model name='x'><BodySet><objects>\n<Body name='b'><mass>heavy</mass></Body>")
    with pytest.raises(msk.ParseError) as e:
        msk.Model.load(str(bad))
    assert str(bad) in str(e.value)
    assert isinstance(e.value, ValueError)


def test_the_tool_error_message_is_the_cli_line(tool, tmp_path):
    missing = str(tmp_path / "missing.trc")
    with pytest.raises(msk.ParseError) as e:
        msk.run_ik(model=ARM26, markers=missing, output=str(tmp_path / "ik.mot"))
    r = tool("msk-ik", "--model", ARM26, "--markers", missing, "-o", tmp_path / "ik.mot")
    assert r.returncode != 0
    assert str(e.value) in r.stderr


def test_ik_equals_opensim_and_the_cli_bit_for_bit(tool, tmp_path):
    setup = f"{TUTORIAL}/InverseKinematics/arm26_Setup_InverseKinematics.xml"
    out = str(tmp_path / "py" / "ik.mot")
    calls = []
    r = msk.run_ik(setup=setup, model=ARM26, markers=f"{TUTORIAL}/arm26_elbow_flex.trc", output=out, progress=lambda d, n: calls.append((d, n)))
    assert r.failed == 0 and r.frames > 0
    assert calls[-1] == (r.frames, r.frames)
    motion = r.outputs[out]
    ref = msk.read_mot(f"{TUTORIAL}/InverseKinematics/arm26_InverseKinematics.mot")
    for name in ("r_shoulder_elev", "r_elbow_flex"):
        assert np.max(np.abs(motion.column(name) - ref.column(name))) < 0.05  # degrees, as the C++ test
    # The command line on the same input writes the same bytes as the Python run's tables.
    assert tool("msk-ik", "--setup", setup, "--model", ARM26, "--markers", f"{TUTORIAL}/arm26_elbow_flex.trc", "-o", tmp_path / "cli" / "ik.mot").returncode == 0
    r.write()
    assert (tmp_path / "py" / "ik.mot").read_bytes() == (tmp_path / "cli" / "ik.mot").read_bytes()


def test_ik_from_file_coordinate_task_follows_the_coordinates_file(tmp_path):
    # The setup's elbow task takes its value from_file; coordinates= gives the file: a straight
    # line of the elbow angle in time (degrees), which the task (weight 1e6) holds at every frame.
    text = open(f"{TUTORIAL}/InverseKinematics/arm26_Setup_InverseKinematics.xml").read()
    end = text.index("</objects>", text.index("<IKTaskSet"))
    task = '<IKCoordinateTask name="r_elbow_flex"><apply>true</apply><weight>1e6</weight><value_type>from_file</value_type></IKCoordinateTask>'
    setup = tmp_path / "setup.xml"
    setup.write_text(text[:end] + task + text[end:])
    rows = "".join(f"{0.05 * k:.2f}\t{30 + 40 * 0.05 * k:.6f}\n" for k in range(21))
    line = tmp_path / "elbow.mot"
    line.write_text("elbow\nversion=1\nnRows=21\nnColumns=2\ninDegrees=yes\nendheader\ntime\tr_elbow_flex\n" + rows)
    r = msk.run_ik(setup=str(setup), model=ARM26, markers=f"{TUTORIAL}/arm26_elbow_flex.trc", output=str(tmp_path / "ik.mot"), coordinates=str(line))
    motion = r.outputs[str(tmp_path / "ik.mot")]
    assert np.max(np.abs(motion.column("r_elbow_flex") - (30 + 40 * motion.time))) < 1e-3
    with pytest.raises(msk.ParseError, match="from_file"):
        msk.run_ik(setup=str(setup), model=ARM26, markers=f"{TUTORIAL}/arm26_elbow_flex.trc", output=str(tmp_path / "x.mot"))


def test_id_and_so_write_what_the_cli_writes(tool, tmp_path):
    motion = f"{TUTORIAL}/InverseKinematics/arm26_InverseKinematics.mot"
    r = msk.run_id(model=ARM26, coordinates=motion, lowpass=6, output=str(tmp_path / "py" / "id.sto"))
    r.write()
    assert tool("msk-id", "--model", ARM26, "--coordinates", motion, "--lowpass", 6, "-o", tmp_path / "cli" / "id.sto").returncode == 0
    assert (tmp_path / "py" / "id.sto").read_bytes() == (tmp_path / "cli" / "id.sto").read_bytes()
    so = msk.run_so(model=ARM26, coordinates=motion, lowpass=6, objective="opensim", output=str(tmp_path / "py_so"))
    assert so.failed == 0
    so.write()
    assert tool("msk-so", "--model", ARM26, "--coordinates", motion, "--lowpass", 6, "--objective", "opensim", "-o", tmp_path / "cli_so").returncode == 0
    py_files = sorted(p.name for p in (tmp_path / "py_so").iterdir())
    assert py_files == sorted(p.name for p in (tmp_path / "cli_so").iterdir())
    for name in py_files:
        assert (tmp_path / "py_so" / name).read_bytes() == (tmp_path / "cli_so" / name).read_bytes(), name


def _opensim_moment_arms():
    rows = list(csv.reader(open(source("tests/reference/opensim-4.6/mobl/moment_arms_seed1.csv"))))
    return rows[0], rows[1:]


def test_lengths_and_moment_arms_against_opensim_on_mobl():
    """OpenSim 4.6's lengths and −dL/dq (moment_arms_seed1.csv) on its 200 random poses."""
    m = msk.Model.load(MOBL)
    header, rows = _opensim_moment_arms()
    coords = header[1:8]
    muscles = m.muscle_names
    poses = {}
    for row in rows:
        poses.setdefault(int(row[0]), [float(x) for x in row[1:8]])
    q = np.tile(m.default_coordinates(), (len(poses), 1))
    index = [m.coordinate_names.index(c) for c in coords]
    order = sorted(poses)
    for k, p in enumerate(order):
        q[k, index] = poses[p]
    L, R = msk.lengths_and_moment_arms(m, q, coordinates=coords)
    assert L.shape == (len(order), len(muscles)) and R.shape == (len(order), len(muscles), 7)
    length_ok = arm_ok = samples = 0
    where = {p: k for k, p in enumerate(order)}
    for row in rows:
        k, j = where[int(row[0])], muscles.index(row[8])
        if row[9] == "nan":
            continue
        samples += 1
        length_ok += abs(L[k, j] - float(row[9])) < 1e-6
        fdma = np.array([float(x) for x in row[17:24]])
        arm_ok += np.all(np.abs(R[k, j] - fdma) < 1e-4)
    # The C++ test's figures (tests/msk/path/moment_arm_test.cpp): nearly every sample agrees.
    assert length_ok > 0.97 * samples
    assert arm_ok > 0.95 * samples


def test_moment_arms_equal_the_muscle_analysis_tool_bit_for_bit(tmp_path):
    m = msk.Model.load(MOBL)
    motion = source("tests/reference/opensim-4.6/mobl/synthetic_motion.mot")
    q = m.coordinates_from(msk.read_mot(motion))
    L, R = msk.lengths_and_moment_arms(m, q)
    r = msk.run_muscle_analysis(model=MOBL, coordinates=motion, output=str(tmp_path))
    tables = {path.rsplit("_MuscleAnalysis_", 1)[1][:-4]: t for path, t in r.outputs.items()}
    assert np.array_equal(tables["Length"].values, L)
    for c, name in enumerate(m.independent_coordinates):
        assert np.array_equal(tables["MomentArm_" + name].values, R[:, :, c])


def test_marker_positions_equal_msk_fk(tool, tmp_path):
    motion = f"{TUTORIAL}/InverseKinematics/arm26_InverseKinematics.mot"
    m = msk.Model.load(ARM26)
    q = m.coordinates_from(msk.read_mot(motion))
    p = msk.marker_positions(m, q)
    assert tool("msk-fk", "--model", ARM26, "--coordinates", motion, "-o", tmp_path / "fk.trc").returncode == 0
    trc = msk.read_trc(str(tmp_path / "fk.trc"))
    trc.convert_units("m")
    for k, name in enumerate(m.marker_names):
        assert np.max(np.abs(trc.marker(name) - p[:, k, :])) < 1e-12
    X = msk.body_transforms(m, q)
    assert X.shape == (q.shape[0], len(m.body_names), 4, 4)
    assert np.allclose(X[:, 0], np.eye(4))  # ground


def test_tables_round_trip_exactly(tmp_path):
    t = msk.Table(["a", "b"], np.array([0.0, 0.1, 0.2]), np.random.default_rng(1).normal(size=(3, 2)), name="x")
    msk.write_sto(str(tmp_path / "t.sto"), t)
    back = msk.read_sto(str(tmp_path / "t.sto"))
    assert back.labels == ["a", "b"]
    assert np.array_equal(back.values, t.values) and np.array_equal(back.time, t.time)
    with pytest.raises(ValueError):
        msk.Table(["a"], np.zeros(3), np.zeros((3, 2)))


def test_envelope_against_scipy():
    """The same reference and tolerance as tests/msk/emg/scipy_reference_test.cpp: 1e-9 of the range."""
    signal = np.loadtxt(source("tests/reference/scipy-emg/signal_trial1.csv"), delimiter=",", skiprows=1)
    ref = np.loadtxt(source("tests/reference/scipy-emg/envelope_trial1.csv"), delimiter=",", skiprows=1)
    for c in range(1, 4):
        env = msk.linear_envelope(signal[:, c], 1000.0)
        assert np.max(np.abs(env - ref[:, c])) < 1e-9 * np.ptp(ref[:, c])


def test_grip_model_round_trip():
    """Samples drawn from a known two-slope model are fitted back to it."""
    truth = msk.GripModel(knee_force=0.3, knee_activation=0.4, slope_low=0.75, slope_high=1.4)
    rng = np.random.default_rng(3)
    a = rng.uniform(0.05, 0.95, 400)
    f = np.array([truth.force(x) for x in a])
    fit = msk.fit_grip_model(np.repeat(np.arange(8), 50).astype(np.int32), a, f)
    g = fit["model"]
    assert abs(g.knee_activation - 0.4) < 1e-6 and abs(g.slope_low - 0.75) < 1e-6 and abs(g.slope_high - 1.4) < 1e-6
    assert fit["rmse"] < 1e-9


def test_inverse_kinematics_in_memory_equals_the_ik_tool(tmp_path):
    m = msk.Model.load(ARM26)
    trc = f"{TUTORIAL}/arm26_elbow_flex.trc"
    calls = []
    r = msk.inverse_kinematics(m, msk.read_trc(trc), progress=lambda d, n: calls.append(d))
    assert r["failed"] == 0 and r["q"].shape == (len(r["time"]), m.num_coordinates)
    assert calls[-1] == len(r["time"])
    tool = msk.run_ik(model=ARM26, markers=trc, output=str(tmp_path / "ik.mot"))
    q_tool = m.coordinates_from(tool.outputs[str(tmp_path / "ik.mot")])
    assert np.max(np.abs(r["q"] - q_tool)) < 1e-12  # the tool's .mot holds degrees: one conversion apart
    errors = next(t for p, t in tool.outputs.items() if p.endswith("_ik_marker_errors.sto"))
    assert errors.labels == r["error_labels"]
    assert np.array_equal(errors.values, r["errors"])
    with pytest.raises(ValueError, match="no marker"):
        msk.inverse_kinematics(m, msk.read_trc(trc), weights={"nope": 1.0})


def test_inverse_dynamics_in_memory_equals_the_id_tool(tmp_path):
    m = msk.Model.load(ARM26)
    motion = f"{TUTORIAL}/InverseKinematics/arm26_InverseKinematics.mot"
    table = msk.read_mot(motion)
    tau = msk.inverse_dynamics(m, table.time, m.coordinates_from(table), lowpass=6)
    tool = msk.run_id(model=ARM26, coordinates=motion, lowpass=6, output=str(tmp_path / "id.sto"))
    assert np.array_equal(tool.outputs[str(tmp_path / "id.sto")].values, tau)


def test_model_edits_return_edited_copies(tmp_path):
    m = msk.Model.load(ARM26)
    locked = m.lock({"r_elbow_flex": np.pi / 2})
    elbow = locked.coordinates[locked.coordinate_names.index("r_elbow_flex")]
    assert elbow.locked and elbow.default_value == np.pi / 2
    assert not m.coordinates[m.coordinate_names.index("r_elbow_flex")].locked  # the original is unchanged
    assert locked.weld(["r_elbow"]).num_coordinates == m.num_coordinates - 1
    assert m.remove_muscles(keep=["BIClong", "TRIlong"]).muscle_names == ["TRIlong", "BIClong"]
    assert len(m.remove_muscles(["BIClong"]).muscle_names) == len(m.muscle_names) - 1
    scaled = m.scale({"r_humerus": 1.1}, preserve_mass_distribution=True)
    scaled.write(str(tmp_path / "scaled.osim"))
    assert msk.Model.load(str(tmp_path / "scaled.osim")).muscle_names == m.muscle_names
    heavy = m.set_mass("r_humerus", 2.0, [0, -0.15, 0], np.diag([0.01, 0.002, 0.01]))
    assert "r_humerus" in heavy.info()
    arm = msk.thesis_arm(msk.Model.load(MOBL), humerus=0.31, forearm=0.27, body_mass=75)
    assert len(arm.independent_coordinates) == 5


def test_wrong_shapes_are_value_errors_naming_the_expected_shape():
    m = msk.Model.load(ARM26)
    with pytest.raises(ValueError, match="2 coordinates"):
        msk.lengths_and_moment_arms(m, np.zeros((4, 3)))
    with pytest.raises(ValueError, match="1-D .* or 2-D"):
        msk.marker_positions(m, np.zeros((2, 2, 2)))
    with pytest.raises(ValueError, match="3 x 3"):
        m.set_mass("r_humerus", 2.0, [0, 0, 0], np.eye(2))
    with pytest.raises(ValueError, match="3 entries"):
        m.set_mass("r_humerus", 2.0, [0, 0], np.eye(3))
    with pytest.raises(ValueError, match="one factor or three"):
        m.scale({"r_humerus": [1.0, 2.0]})
    with pytest.raises(ValueError):
        m.scale({"no_such_body": 1.0})


def test_muscle_geometry_keeps_its_workspace_and_gives_the_same_numbers():
    m = msk.Model.load(MOBL)
    q = m.coordinates_from(msk.read_mot(source("tests/reference/opensim-4.6/mobl/synthetic_motion.mot")))
    geometry = msk.MuscleGeometry(m, muscles=["BIClong", "DELT1"])
    L, R = msk.lengths_and_moment_arms(m, q[:20], muscles=["BIClong", "DELT1"])
    for k in range(20):
        l, r = geometry.lengths_and_moment_arms(q[k])
        assert np.array_equal(l[0], L[k]) and np.array_equal(r[0], R[k])


def test_grip_session_and_calibration_write_what_phri_sim_and_msk_emg_write(tool, tmp_path):
    assert msk.simulate_grip_session(str(tmp_path / "s"), participant="P3", seed=3, outliers=1) == 18
    assert tool("phri-sim", "grip-session", "--participant", "P3", "--seed", 3, "--outliers", 1, "-o", tmp_path / "cli_s").returncode == 0
    for f in ("session.json", "isometric01_emg.sto", "exercise18_grip.sto", "truth.json"):
        assert (tmp_path / "s" / f).read_bytes() == (tmp_path / "cli_s" / f).read_bytes(), f
    c = msk.calibrate_grip(str(tmp_path / "s" / "session.json"), output=str(tmp_path / "cal"))
    truth = json.loads((tmp_path / "s" / "truth.json").read_text())
    assert [c["trials"][k]["name"] for k in c["outliers"]] == truth["outlier_trials"]
    assert abs(c["model"].knee_activation - truth["participant"]["knee_activation"]) < 0.05
    assert tool("msk-emg", "session", "--manifest", tmp_path / "s" / "session.json", "-o", tmp_path / "cli_cal").returncode == 0
    for f in ("grip_model.json", "samples.csv", "report.md"):
        assert (tmp_path / "cal" / f).read_bytes() == (tmp_path / "cli_cal" / f).read_bytes(), f
    pooled = msk.pool_grip_calibrations([str(tmp_path / "cal"), str(tmp_path / "cli_cal")])
    assert pooled["participants"] == ["P3", "P3"] and pooled["fatigue_df_within"] == 6
    with pytest.raises(ValueError, match="range_top"):
        msk.calibrate_grip(str(tmp_path / "s" / "session.json"), range_top="max")
    with pytest.raises(msk.ParseError, match="session.json"):
        (tmp_path / "bad").mkdir()
        (tmp_path / "bad" / "session.json").write_text('{"trials": []}')
        msk.calibrate_grip(str(tmp_path / "bad" / "session.json"))


def test_simulate_trial_and_run_trial_write_what_phri_sim_and_msk_trial_write(tool, tmp_path):
    robot, handle = source("models/sawyer/sawyer.urdf"), source("models/sawyer/handle.json")
    msk.simulate_grip_session(str(tmp_path / "session"), seed=5)
    msk.calibrate_grip(str(tmp_path / "session" / "session.json"), output=str(tmp_path / "calibration"))
    participant, calibration = str(tmp_path / "session" / "truth.json"), str(tmp_path / "calibration" / "grip_model.json")
    summary = msk.simulate_trial(MOBL, robot, handle, str(tmp_path / "trial"), marker_noise=0.001, participant=participant)
    assert "trial" in summary
    sim = tool("phri-sim", "--model", MOBL, "--robot", robot, "--handle", handle, "--marker-noise", 0.001, "--participant", participant,
               "-o", tmp_path / "cli_trial")
    assert sim.returncode == 0, sim.stderr
    for f in ("markers.trc", "robot_joints.sto", "wrench.sto", "emg.sto"):  # the simulation is phri-sim's, to the byte
        assert (tmp_path / "trial" / f).read_bytes() == (tmp_path / "cli_trial" / f).read_bytes(), f
    manifest = tmp_path / "trial" / "trial.json"
    t = msk.read_fitts_trial(str(manifest))  # phri-assess fitts --manifests' row
    truth = json.loads(manifest.read_text())["truth"]
    assert t["participant"] == "P01" and t["distance"] == 0.18 and abs(t["movement_time"] - truth["movement_time_s"]) < 0.021
    assert tool("phri-assess", "fitts", "--manifests", f"{manifest},{manifest},{manifest}", "-o", tmp_path / "fitts").returncode != 0  # one D: no fit
    a = msk.run_trial(str(manifest), grip_calibration=calibration)
    assert a.ik_failed == 0 and a.so_failed == 0
    assert all(passed for passed, _ in a.checks), a.checks
    assert any("FDP/EDC activation within 0.05 RMS" in what for _, what in a.checks)
    assert a.activations.num_frames == a.coordinates.num_frames > 0
    a.write(str(tmp_path / "py"))
    assert tool("msk-trial", "--manifest", manifest, "--grip-calibration", calibration, "-o", tmp_path / "cli").returncode == 0
    for f in ("ik.mot", "id.sto", "StaticOptimization_activation.sto"):
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f


def test_static_optimization_in_memory_equals_the_so_tool(tmp_path):
    m = msk.Model.load(ARM26)
    motion = f"{TUTORIAL}/InverseKinematics/arm26_InverseKinematics.mot"
    table = msk.read_mot(motion)
    held = msk.Table(["BIClong"], table.time[[0, -1]], np.array([[0.05], [0.05]]))
    msk.write_sto(str(tmp_path / "held.sto"), held)
    r = msk.static_optimization(m, table.time, m.coordinates_from(table), lowpass=6, objective="opensim", fixed_activations=held)
    tool = msk.run_so(model=ARM26, coordinates=motion, lowpass=6, objective="opensim", fix_activations=str(tmp_path / "held.sto"), output=str(tmp_path))
    act = next(t for p, t in tool.outputs.items() if p.endswith("_activation.sto"))
    assert r["failed"] == tool.failed == 0
    assert r["actuators"] == act.labels
    assert np.array_equal(r["activation"], act.values)
    assert np.all(r["activation"][:, r["actuators"].index("BIClong")] == 0.05)
    with pytest.raises(ValueError, match="objective"):
        msk.static_optimization(m, table.time, m.coordinates_from(table), objective="fastest")


def test_intent_model_training_and_inference_equal_phri_mp(tool, tmp_path):
    robot, handle = source("models/sawyer/sawyer.urdf"), source("models/sawyer/handle.json")
    trials = []
    for k, direction in enumerate((45, 45, 135, 135)):
        out = tmp_path / f"d{k}"
        msk.simulate_trial(MOBL, robot, handle, str(out), direction=direction, seed=k + 2, arm_model="as-given")
        trials.append(str(out / "trial.json"))
    info = msk.train_intent_model(trials, str(tmp_path / "py_model.json"), cv_folds=0)
    assert info["demonstrations"] == 4
    assert tool("phri-mp", "train", "--trials", ",".join(trials), "--cv-folds", 0, "-o", tmp_path / "cli_model.json").returncode == 0
    assert (tmp_path / "py_model.json").read_bytes() == (tmp_path / "cli_model.json").read_bytes()
    r = msk.infer_trial_intent(str(tmp_path / "py_model.json"), trials[0], fraction=0.3)
    assert r["scored"] and r["trajectory"].shape[1] == 3 and 0 < r["phase"] <= 1  # the grip point in 3-D by default
    assert np.array_equal(r["path"], r["trajectory"])
    assert tool("phri-mp", "infer", "--model", tmp_path / "cli_model.json", "--trial", trials[0], "-o", tmp_path / "intent.sto").returncode == 0
    assert np.array_equal(msk.read_sto(str(tmp_path / "intent.sto")).values, r["trajectory"])
    with pytest.raises(ValueError, match="intent method"):
        msk.infer_trial_intent(str(tmp_path / "py_model.json"), trials[0], method="mind-reading")
    # pHRIP-q: the joint angles, and their grip point through the robot's forward kinematics.
    msk.train_intent_model(trials, str(tmp_path / "q_model.json"), cv_folds=0, space="joints")
    q = msk.infer_trial_intent(str(tmp_path / "q_model.json"), trials[0], fraction=0.3)
    # A demonstration of its own model: 0.25 mm, against 81 mm for the prior mean.
    assert q["trajectory"].shape[1] == 7 and q["path"].shape[1] == 3 and q["rmse"] < 0.005 and q["rmse"] < q["prior_rmse"] / 10
    with pytest.raises(ValueError, match="intent space"):
        msk.train_intent_model(trials, str(tmp_path / "x.json"), cv_folds=0, space="polar")
    # phri-mp eval: the same two files, to the byte.
    e = msk.evaluate_intent_model(str(tmp_path / "cli_model.json"), trials[2:], fractions=[0.3], output=str(tmp_path / "py_eval"))
    assert e["trials"] == 2 and "| pHRIP (force) | 30 % | " in e["summary_md"]
    assert tool("phri-mp", "eval", "--model", tmp_path / "cli_model.json", "--trials", ",".join(trials[2:]), "--fractions", 0.3,
                "-o", tmp_path / "cli_eval").returncode == 0
    for f in ("intent_eval_trials.csv", "intent_eval.md"):
        assert (tmp_path / "py_eval" / f).read_bytes() == (tmp_path / "cli_eval" / f).read_bytes(), f


def test_emg_steps_against_scipy():
    """Trimming, sliding RMS and the spectrum features: the references of tests/msk/emg/scipy_reference_test.cpp."""
    signal = np.loadtxt(source("tests/reference/scipy-emg/signal_trial1.csv"), delimiter=",", skiprows=1)
    rms_ref = np.loadtxt(source("tests/reference/scipy-emg/rms_trial1.csv"), delimiter=",", skiprows=1)
    trimmed_ref = np.loadtxt(source("tests/reference/scipy-emg/envelope_trimmed_trial1.csv"), delimiter=",", skiprows=1)
    first, count = msk.trim_ends(signal.shape[0], 1000.0, 0.5)
    assert (first, count) == (500, 7000)
    env = msk.linear_envelope(signal[:, 1], 1000.0)
    assert np.max(np.abs(env[first:first + count] - trimmed_ref[:, 2])) < 1e-9 * np.ptp(env)
    start, rms = msk.sliding_rms(signal[:, 1], 250, 50)
    assert len(rms) == 156 and start[-1] == 7750
    assert np.max(np.abs(rms - rms_ref[:, 6]) / np.abs(rms_ref[:, 6])) < 1e-12
    f, S = msk.welch_psd(signal[:, 1], 1000.0)
    assert msk.peak_frequency(f, S) == f[np.argmax(S)]
    assert msk.mean_frequency(f, S) == pytest.approx(np.sum(f * S) / np.sum(S), rel=1e-12)
    X = msk.real_dft(signal[:, 1])
    assert np.allclose(X, np.fft.rfft(signal[:, 1]), rtol=0, atol=1e-9 * np.max(np.abs(X)))
    assert np.allclose(msk.real_dft_frequencies(8000, 1000.0), np.fft.rfftfreq(8000, 1 / 1000.0))
    low, high = msk.intensity_range([(start / 1000.0, (start + 250) / 1000.0, rms)])
    assert low == pytest.approx(np.min(rms[(start / 1000.0 >= 0.5) & ((start + 250) / 1000.0 <= 3.0)])) and high == np.max(rms)


def test_a_table_keeps_its_shape():
    t = msk.Table(["a", "b"], np.array([0.0, 0.1, 0.2]), np.zeros((3, 2)))
    t.values = np.ones((3, 2))
    assert np.array_equal(t.values, np.ones((3, 2)))
    with pytest.raises(ValueError, match="3 x 2"):
        t.values = np.ones((2, 2))
    with pytest.raises(ValueError, match="time"):
        t.time = np.zeros(4)
    with pytest.raises(ValueError, match="labels"):
        t.labels = ["a"]
    markers = msk.read_trc(f"{TUTORIAL}/arm26_elbow_flex.trc")
    with pytest.raises(ValueError, match="positions"):
        markers.positions = np.zeros((2, 2))


def test_emg_file_commands_write_what_msk_emg_writes(tool, tmp_path):
    """msk-emg process, fatigue and apply-grip as whole commands: the same files, to the byte."""
    trials = [source(f"tests/reference/scipy-emg/signal_trial{k}.csv") for k in (1, 2, 3)]
    for name, run in (("process", msk.run_emg_process), ("fatigue", msk.run_emg_fatigue)):
        r = run(trials, str(tmp_path / f"py_{name}"))
        assert len(r.outputs) > 3 and all(isinstance(text, str) for text in r.outputs.values())
        r.write()
        assert tool("msk-emg", name, "--emg", *trials, "-o", tmp_path / f"cli_{name}").returncode == 0
        for path in r.outputs:
            rel = path.split(f"py_{name}/", 1)[1]
            assert (tmp_path / f"py_{name}" / rel).read_bytes() == (tmp_path / f"cli_{name}" / rel).read_bytes(), rel
    model = tmp_path / "grip.json"
    model.write_text('{"knee_force": 0.3, "knee_activation": 0.42, "slope_low": 0.7, "slope_high": 1.2}')
    force = tmp_path / "force.sto"
    msk.write_sto(str(force), msk.Table(["grip_force"], np.linspace(0, 1, 11), np.linspace(10, 400, 11).reshape(11, 1)))
    r = msk.run_apply_grip(str(model), str(force), [0.0, 400.0], str(tmp_path / "py_act.sto"))
    r.write()
    assert tool("msk-emg", "apply-grip", "--model", model, "--force", force, "--force-range", 0, 400, "-o", tmp_path / "cli_act.sto").returncode == 0
    assert (tmp_path / "py_act.sto").read_bytes() == (tmp_path / "cli_act.sto").read_bytes()
    with pytest.raises(msk.ParseError, match="no_such.csv"):
        msk.run_emg_process([str(tmp_path / "no_such.csv")], str(tmp_path / "none"))


def test_a_table_as_a_pandas_dataframe_indexed_by_time():
    import pandas  # scripts/setup.sh installs python3-pandas: this test runs, it is never skipped

    t = msk.read_mot(f"{TUTORIAL}/InverseKinematics/arm26_InverseKinematics.mot")
    df = t.to_pandas()
    assert isinstance(df, pandas.DataFrame) and df.index.name == "time"
    assert list(df.columns) == t.labels and np.array_equal(df.index.to_numpy(), t.time) and np.array_equal(df.to_numpy(), t.values)
