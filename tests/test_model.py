"""Structure of the assembled model: coordinates, M, K, C, A."""
import numpy as np
import pytest

from robusthunt.model import elements, modes, statespace, units
from robusthunt.model.car import build_model, dof_layout, vehicle_values


def test_the_paper_has_25_coordinates(vehicle):
    parts = statespace.system_parts(vehicle)
    assert parts.ndof == 17                      # 4 x 2 + 2 x 3 + 3
    assert parts.G.shape[1] == 8                 # massless Maxwell nodes
    assert parts.ndof + parts.G.shape[1] == 25   # Section 2.1
    assert parts.nstate == 42                    # first-order states: 2 x 17 + 8


def test_mass_matrix_diagonal_positive(vehicle):
    m = build_model(vehicle)
    assert np.all(m.mass > 0)
    total_lateral = sum(m.mass[m.dof_names.index(n)] for n in m.dof_names if n.startswith("y_"))
    assert total_lateral == pytest.approx(4 * 1639 + 2 * 2328 + 38936)


def test_suspension_matrices_symmetric_psd(vehicle, table3_designs):
    m = build_model(vehicle)
    values = {**vehicle_values(vehicle), **statespace.design_values(units.design_to_si(table3_designs[0]))}
    K, C = elements.assemble(m.elements, values, m.ndof)
    np.testing.assert_allclose(K, K.T, atol=1e-6)
    np.testing.assert_allclose(C, C.T, atol=1e-9)
    assert np.linalg.eigvalsh(K).min() > -1e-6 * np.abs(K).max()
    assert np.linalg.eigvalsh(C).min() > -1e-6 * np.abs(C).max()


def test_rotating_arm_couples_wheelset_lateral_and_yaw(vehicle):
    """The joint l_b from the axle makes kpy act on yaw: K[y_w, psi_w] = ±kpy * l_b * n_boxes."""
    m = build_model(vehicle)
    kpy = 5e6
    K, _ = elements.assemble([e for e in m.elements if e.k == "kpy"], {"kpy": kpy}, m.ndof)
    i, j = m.dof_names.index("y_w1"), m.dof_names.index("psi_w1")
    assert abs(K[i, j]) == pytest.approx(2 * kpy * vehicle.l_b)
    assert K[j, j] == pytest.approx(2 * kpy * vehicle.l_b ** 2)


def test_eigenvalues_in_conjugate_pairs(vehicle, table3_designs):
    parts = statespace.system_parts(vehicle)
    A = statespace.state_matrix_for(parts, units.design_to_si(table3_designs[2]), 350 / 3.6, 0.17)
    s = np.linalg.eigvals(A)
    s_sorted = np.sort_complex(s)
    np.testing.assert_allclose(np.sort_complex(np.conj(s)), s_sorted, atol=1e-8 * np.abs(s).max())


@pytest.mark.parametrize("kmh", [2.0, 10.0])
def test_all_modes_stable_at_very_low_speed(vehicle, random_designs, kmh):
    parts = statespace.system_parts(vehicle)
    for d in random_designs:
        A = statespace.state_matrix_for(parts, units.design_to_si(d), kmh / 3.6, 0.17)
        assert np.linalg.eigvals(A).real.max() < 0


def test_reordering_coordinates_changes_nothing(vehicle, rule, table3_designs):
    names = dof_layout()
    perm = tuple(np.random.default_rng(3).permutation(names))
    p0 = statespace.system_parts(vehicle)
    p1 = statespace.system_parts(vehicle, perm)
    for d in table3_designs[:3]:
        A0 = statespace.state_matrix_for(p0, units.design_to_si(d), 300 / 3.6, 0.2)
        A1 = statespace.state_matrix_for(p1, units.design_to_si(d), 300 / 3.6, 0.2)
        s0, s1 = np.sort_complex(np.linalg.eigvals(A0)), np.sort_complex(np.linalg.eigvals(A1))
        np.testing.assert_allclose(s1, s0, rtol=1e-9, atol=1e-9)
        m0, m1 = modes.modes(A0, p0.model, rule), modes.modes(A1, p1.model, rule)
        assert m1.zeta[m1.hunting] == pytest.approx(m0.zeta[m0.hunting], abs=1e-10)


def test_affine_basis_equals_direct_assembly(vehicle, random_designs):
    parts = statespace.system_parts(vehicle)
    B = statespace.affine_basis(parts, 250 / 3.6, 0.12)
    si = units.design_to_si(random_designs)
    theta = statespace.design_coefficients(si)
    for d, t in zip(si, theta):
        A = statespace.state_matrix_for(parts, d, 250 / 3.6, 0.12)
        np.testing.assert_allclose(np.tensordot(t, B, axes=1), A, rtol=1e-12, atol=1e-9)


def test_maxwell_node_tends_to_plain_dashpot(vehicle, table3_designs):
    """A very stiff series spring makes the Maxwell damper a plain dashpot: compare the
    least-damped roots with an independent model where csx, csy act as dashpots in C."""
    parts = statespace.system_parts(vehicle)
    d = units.design_to_si(table3_designs[4]).copy()
    d[4] = d[5] = 1e13  # kncsx, kncsy -> rigid
    A = statespace.state_matrix_for(parts, d, 300 / 3.6, 0.17)
    s = np.linalg.eigvals(A)
    m = parts.model
    # the same elements with the Maxwell dampers swapped for dashpots
    swapped = [elements.dashpot(e.name, e.g, e.c) if e.kind == "maxwell" else e for e in m.elements]
    values = {**vehicle_values(vehicle), **statespace.design_values(d)}
    K, C = elements.assemble(swapped, values, m.ndof)
    from robusthunt.model.creep import creep_matrices
    Kc, Cc = creep_matrices(m.ndof, m.wheelsets, vehicle.f11, vehicle.f22, vehicle.l0, vehicle.r_0, 300 / 3.6, 0.17)
    A2 = statespace.state_matrix(m.mass, K + Kc, C + Cc, np.zeros((m.ndof, 0)), np.zeros(0), np.zeros(0))
    s2 = np.linalg.eigvals(A2)
    def osc(x):
        return np.sort_complex(x[(x.imag > 0) & (np.abs(x) < 200)])
    np.testing.assert_allclose(osc(s), osc(s2), rtol=1e-4)
