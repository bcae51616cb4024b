"""The arm's dynamics with numpy in and out, and Result.simulate."""
import numpy as np
import pytest

import twolink


@pytest.fixture(scope="module")
def lift(source_dir):
    return twolink.load_config(str(source_dir / "examples" / "vertical-lift" / "vertical-lift.yaml"))


def test_inverse_and_forward_dynamics_are_inverses_row_by_row(lift):
    arm = lift.problem.arm
    rng = np.random.default_rng(7)
    phi, dphi, ddphi = (rng.uniform(-2, 2, (50, 2)) for _ in range(3))
    tau = twolink.inverse_dynamics(arm, phi, dphi, ddphi)
    assert tau.shape == (50, 2)
    back = twolink.forward_dynamics(arm, phi, dphi, tau)
    np.testing.assert_allclose(back, ddphi, rtol=0, atol=1e-9)
    # tau = M ddphi + Q: the torque's part that depends on ddphi is M ddphi.
    m = twolink.mass_matrix(arm, phi)
    assert m.shape == (50, 2, 2)
    np.testing.assert_allclose(m, m.transpose(0, 2, 1))
    q = twolink.inverse_dynamics(arm, phi, dphi, np.zeros((50, 2)))
    np.testing.assert_allclose(tau - q, np.einsum("nij,nj->ni", m, ddphi), atol=1e-9)
    # One state: (2,) arrays in, (2,) out.
    one = twolink.inverse_dynamics(arm, phi[0], dphi[0], ddphi[0])
    assert one.shape == (2,)
    np.testing.assert_allclose(one, tau[0])
    assert twolink.mass_matrix(arm, phi[0]).shape == (2, 2)
    # Holding still against gravity at phi = 0 (both links along +y): the shoulder
    # carries every mass's moment.
    a = arm
    moment = a.m1 * a.lc1 + (a.ma + a.m2 + a.mb) * a.l1 + a.m2 * a.lc2 + a.mb * a.l2
    hold = twolink.inverse_dynamics(arm, [0.0, 0.0], [0.0, 0.0], [0.0, 0.0])
    assert hold[0] == pytest.approx(a.g * moment, rel=1e-12)
    with pytest.raises(twolink.InputError, match="same number of rows"):
        twolink.inverse_dynamics(arm, phi, dphi[:3], ddphi)
    with pytest.raises(twolink.InputError, match=r"\(2,\) or \(n, 2\)"):
        twolink.mass_matrix(arm, np.zeros(3))


def test_simulate_tracks_the_plan_and_a_payload_mismatch_costs(lift):
    result = twolink.plan(lift)
    exact = result.simulate(rate=0)
    assert exact["summary"]["max_tip_error"] < 1e-6
    planned = result.simulate()
    heavy = result.simulate(arm={"mb": 4.0})
    assert planned["summary"]["max_tip_error"] < 1e-4
    assert heavy["summary"]["max_tip_error"] > 50 * planned["summary"]["max_tip_error"]
    assert heavy["summary"]["simulate"]["arm"]["mb"] == 4.0
    n = heavy["summary"]["cycles"]
    assert heavy["t"].shape == (n,) and heavy["tau_applied"].shape == (n, 2)
    assert heavy["t"][-1] == result.duration
    # An ArmParams as the real arm; gains by hand; bad keys named.
    arm = lift.problem.arm.copy()
    arm.mb = 4.0
    same = result.simulate(arm=arm)
    assert same["summary"]["max_tip_error"] == heavy["summary"]["max_tip_error"]
    loose = result.simulate(kp=[100.0, 20.0], kd=[10.0, 2.0])
    assert loose["summary"]["simulate"]["kp"] == [100.0, 20.0]
    with pytest.raises(twolink.InputError, match="unknown key 'simulate.rat'"):
        result.simulate(rat=10)
