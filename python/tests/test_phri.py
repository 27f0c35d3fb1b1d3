"""phri against Pinocchio's Sawyer reference (tests/reference/pinocchio-sawyer), as the C++ tests."""

import numpy as np
import pytest

import phri
from conftest import source

REF = "tests/reference/pinocchio-sawyer/"


def _csv(name):
    return np.loadtxt(source(REF + name), delimiter=",", skiprows=1)[:, 1:]


@pytest.fixture(scope="module")
def robot():
    return phri.Robot.load(source("models/sawyer/sawyer.urdf"), "base", "right_hand")


def test_forward_kinematics_jacobian_and_rnea_equal_pinocchio(robot):
    q, v, a = _csv("q.csv"), _csv("v.csv"), _csv("a.csv")
    pose, jac, tau = _csv("pose.csv"), _csv("jacobian.csv"), _csv("rnea_tau.csv")
    assert robot.num_joints == 7 and robot.joint_names[0] == "right_j0"
    worst_p = worst_R = worst_J = worst_tau = 0.0
    for k in range(q.shape[0]):
        X = robot.endpoint_pose(q[k])
        worst_p = max(worst_p, np.max(np.abs(X[:3, 3] - pose[k, :3])))
        worst_R = max(worst_R, np.max(np.abs(X[:3, :3].ravel() - pose[k, 3:])))
        worst_J = max(worst_J, np.max(np.abs(robot.jacobian(q[k]).ravel() - jac[k])))
        t = robot.inverse_dynamics(q[k], v[k], a[k])
        worst_tau = max(worst_tau, np.max(np.abs(t - tau[k])) / max(1.0, np.max(np.abs(tau[k]))))
    assert worst_p < 1e-12 and worst_R < 1e-12 and worst_J < 1e-12
    assert worst_tau < 1e-10


def test_damped_least_squares_equals_pinocchio_reference(robot):
    q, xdot, qdot = _csv("q.csv"), _csv("xdot.csv"), _csv("dls_qdot.csv")
    for k in range(q.shape[0]):
        out = phri.damped_least_squares(robot.jacobian(q[k]), xdot[k])
        assert np.max(np.abs(out - qdot[k])) < 1e-10


def test_wrong_sizes_and_files_are_clear_errors(robot, tmp_path):
    with pytest.raises(ValueError, match="7 joints"):
        robot.endpoint_pose(np.zeros(6))
    with pytest.raises(phri.ParseError):
        phri.Robot.load(str(tmp_path / "none.urdf"))


def test_fitts_law_recovers_a_and_b():
    ids = np.array([1.0, 2.0, 3.0, 4.0, 5.0])
    fit = phri.fit_fitts_law(ids, 0.4 + 0.15 * ids)
    assert abs(fit["a"] - 0.4) < 1e-12 and abs(fit["b"] - 0.15) < 1e-12 and abs(fit["r2"] - 1) < 1e-12
    assert phri.index_of_difficulty(0.18, 0.0375) == pytest.approx(np.log2(2 * 0.18 / 0.0375))
