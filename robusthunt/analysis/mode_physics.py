"""What each oscillatory mode of A is, from its eigenvector: energy, kinematics, wheel–rail power.

For an eigenpair (s, x) of the state matrix (state ``[q, q̇, z]``, :mod:`robusthunt.model.statespace`)
with s = σ + iω, φ = x[:ndof] the body displacements and z = x[2 ndof:] the dashpot
elongations of the Maxwell dampers, this module computes, per mode:

**Kinetic-energy distribution.**  ``T_b,d = ½ |s|² m_i |φ_i|²`` for each body group b
(wheelsets, frames, carbody) and direction d (lateral ``y``, yaw ``psi``, roll ``phi``; the
wheelsets have no roll), as shares of the total (:data:`ENERGY_COLUMNS`; the shares by
group are :func:`robusthunt.model.modes.energy_shares`).

**Frames relative to rigid bogies.**  ``frame_relative = Σ_frames m |R φ|² / Σ m |φ|²``
(:func:`robusthunt.model.modes.rigid_bogie_map`): the kinetic energy of each frame's motion relative to the line
through its two wheelsets (and all of its roll), over the mode's kinetic energy; near 0 when
the bogies move as rigid units or follow the carbody, near 1 when a frame moves on its
primary suspension (it may exceed 1: the line may move against the frame).

**Kinematic ratio of the wheelsets** (Klingel).  A wheelset rolling without creep on
conicity λ runs the sine ``y = Y sin(2π x / L_k)`` with Klingel's wavelength
``L_k = 2π sqrt(r0 l0 / λ)``; its yaw is the slope of that path, ``ψ = dy/dx``, so
``|ψ| / |y| = 2π / L_k = ω / v`` with ω = 2π v / L_k.  For a mode we therefore take ::

    κ = v · ‖ψ‖ / (ω · ‖y‖),      v [m/s], ω = Im(s) [rad/s],

with ‖·‖ the Euclidean norm over the four wheelsets' complex amplitudes of ψ [rad] and y [m].
κ = 1 when the wheelsets follow the kinematic path (zero lateral creepage ẏ − vψ up to the
mode's damping); κ ≪ 1 when they slide sideways without yawing, κ ≫ 1 when they yaw without
moving sideways.  The free wheelset's kinematic frequency is ``ω_k = v sqrt(λ / (r0 l0))``
(:func:`klingel_frequency`); ``ω / ω_k`` is reported beside κ.

**Wheel–rail forces' share of the damping: an exact energy balance.**  Write the body
equations as ``M q̈ + (C_s + C_c) q̇ + (K_s + K_c + G kn Gᵀ) q − G kn z = 0`` with the
suspension springs and dashpots (K_s, C_s, symmetric), the creep terms (K_c, C_c,
:mod:`robusthunt.model.creep`) and the Maxwell dampers (series springs kn, dashpots c = kn / rate,
dashpot elongation z, series-spring stretch e = Gᵀq − z).  Multiplying by q̇ᴴ and taking the
real part gives, for any complex solution, ``dE/dt = −D_s − D_m + P_c`` with the mechanical
energy ``E = ½ q̇ᴴ M q̇ + ½ qᴴ K_s q + ½ eᴴ kn e``, the dashpot dissipation ``D_s = q̇ᴴ C_s q̇``,
the Maxwell dissipation ``D_m = Σ c |ż|²`` and the power of the wheel–rail forces
``P_c = −Re(q̇ᴴ (K_c q + C_c q̇))``.  For the mode every term grows as e^{2σt}, so
dE/dt = 2σE exactly and ::

    ζ = σ / |s| = ζ_creep + ζ_susp,   ζ_creep = P_c / (2 E |s|),   ζ_susp = −(D_s + D_m) / (2 E |s|).

ζ_creep > 0: the wheel–rail forces feed the mode (they drive hunting); ζ_creep < 0: they
damp it.  This is chosen over a first-order perturbation ``Re(wᴴ A_c x)/(wᴴ x)`` because it
is a decomposition of σ itself, not a derivative (the creep terms are not small), and
needs no left eigenvector.  ``creep_power_share = |P_c| / (|P_c| + D_s + D_m)`` says how
much of the mode's energy exchange passes through the contact (0: the contact is idle).
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..model import creep, statespace, units
from ..model.car import Model, vehicle_values
from ..model.modes import OSCILLATORY_TOL, rigid_bogie_map
from ..model.units import DESIGN_COLUMNS

#: body group x direction of the kinetic-energy shares, in column order
ENERGY_COLUMNS = ("e_w_y", "e_w_psi", "e_f_y", "e_f_psi", "e_f_phi", "e_c_y", "e_c_psi", "e_c_phi")
#: the columns of :func:`mode_table`
COLUMNS = ("s_real", "s_imag", "freq_hz", "zeta", *ENERGY_COLUMNS, "e_w", "e_f", "e_c",
           "frame_relative", "kinematic_ratio", "klingel_ratio", "zeta_creep", "zeta_susp", "creep_power_share")


def klingel_frequency(speed: float, conicity: float, r0: float, l0: float) -> float:
    """Kinematic (Klingel) angular frequency of a free wheelset, ``ω_k = v sqrt(λ / (r0 l0))``.

    Parameters
    ----------
    speed : float
        Running speed v, m/s.
    conicity : float
        Equivalent conicity λ.
    r0 : float
        Rolling radius, m.
    l0 : float
        Lateral semi-distance of the contact points, m.

    Returns
    -------
    float
        ω_k, rad/s.
    """
    return float(speed * np.sqrt(conicity / (r0 * l0)))


def kinematic_ratio(phi: np.ndarray, s: np.ndarray, speed: float, wheelsets) -> np.ndarray:
    """κ = v ‖ψ‖ / (ω ‖y‖) of the wheelsets (module docstring); 1 = Klingel's kinematic motion.

    Parameters
    ----------
    phi : np.ndarray
        Displacement shapes, shape (ndof, k), complex.
    s : np.ndarray
        Eigenvalues, shape (k,), 1/s (ω = Im s > 0).
    speed : float
        Running speed v, m/s.
    wheelsets : sequence of (int, int)
        ``(y_index, psi_index)`` of each wheelset.

    Returns
    -------
    np.ndarray
        κ, shape (k,), dimensionless (inf where the wheelsets do not move laterally).
    """
    iy = [w[0] for w in wheelsets]
    ipsi = [w[1] for w in wheelsets]
    ny = np.sqrt((np.abs(phi[iy]) ** 2).sum(axis=0))
    npsi = np.sqrt((np.abs(phi[ipsi]) ** 2).sum(axis=0))
    with np.errstate(divide="ignore", invalid="ignore"):
        return speed * npsi / (np.imag(s) * ny)


def _directions(model: Model) -> list[tuple[str, list[int]]]:
    """(column, coordinate indices) of each group x direction of :data:`ENERGY_COLUMNS`."""
    out = []
    for col in ENERGY_COLUMNS:
        _, g, d = col.split("_")
        grp = {"w": "wheelset", "f": "frame", "c": "carbody"}[g]
        idx = [i for i, (n, gg) in enumerate(zip(model.dof_names, model.group)) if gg == grp and n.startswith(d + "_")]
        out.append((col, idx))
    return out


class ModeParts:
    """The split matrices of one vehicle at one (speed, conicity), for :func:`mode_arrays`.

    The suspension stiffness without the creep and the Maxwell series springs is affine in
    the design, ``K_s = K_s0 + kpx P_kpx + kpy P_kpy``; the suspension dashpots ``C_s`` (no
    design parameter) are fixed; the Maxwell nodes carry kn and c = kn / rate of their
    design parameters.

    Parameters
    ----------
    parts : robusthunt.model.statespace.SystemParts
        The vehicle's design-independent parts.
    speed : float
        Running speed v, m/s.
    conicity : float
        Equivalent conicity λ.
    """

    def __init__(self, parts: statespace.SystemParts, speed: float, conicity: float):
        v = parts.vehicle
        self.parts, self.speed, self.conicity = parts, float(speed), float(conicity)
        self.Kc, self.Cc = creep.creep_matrices(parts.ndof, parts.model.wheelsets, v.f11, v.f22, v.l0, v.r_0,
                                                self.speed, self.conicity)
        self.omega_k = klingel_frequency(self.speed, self.conicity, v.r_0, v.l0)
        self.directions = _directions(parts.model)
        self.rigid = rigid_bogie_map(parts.model)
        fixed = vehicle_values(v)
        design_keys = set(DESIGN_COLUMNS)
        self.Ks0 = sum(fixed[k] * p for k, p in parts.K_parts.items() if k not in design_keys)
        self.Ks_design = {k: parts.K_parts[k] for k in ("kpx", "kpy")}
        self.Cs = sum(fixed[k] * p for k, p in parts.C_parts.items())
        self.node_k = [DESIGN_COLUMNS.index(k) for k in parts.node_k]
        self.node_c = [DESIGN_COLUMNS.index(c) for c in parts.node_c]

    def suspension(self, designs_si: np.ndarray):
        """(K_s, kn, c) of SI designs: the suspension stiffness and each Maxwell node's spring and dashpot.

        Parameters
        ----------
        designs_si : np.ndarray
            Designs, shape (d, 6), SI.

        Returns
        -------
        tuple
            K_s (d, ndof, ndof) [N/m ...], kn (d, m) [N/m], c (d, m) [N s/m].
        """
        d = np.atleast_2d(designs_si)
        Ks = self.Ks0[None] + sum(d[:, DESIGN_COLUMNS.index(k), None, None] * p[None]
                                  for k, p in self.Ks_design.items())
        return Ks, d[:, self.node_k], d[:, self.node_c]


def mode_arrays(mp: ModeParts, designs_si: np.ndarray, s: np.ndarray, X: np.ndarray) -> dict[str, np.ndarray]:
    """The physics of every eigenpair of a batch of designs (module docstring), as (d, N) arrays.

    Parameters
    ----------
    mp : ModeParts
        The split matrices at the condition.
    designs_si : np.ndarray
        The designs, shape (d, 6), SI.
    s : np.ndarray
        Eigenvalues of their A, shape (d, N), 1/s.
    X : np.ndarray
        Right eigenvectors as columns, shape (d, N, N).

    Returns
    -------
    dict[str, np.ndarray]
        :data:`COLUMNS` by name, each of shape (d, N) (every eigenpair, oscillatory or not):
        s [1/s], f [Hz], ζ, kinetic-energy shares by group x direction and by group, the
        frames' share of motion relative to a rigid bogie, κ, ω / ω_k, ζ_creep, ζ_susp
        (ζ_creep + ζ_susp = ζ) and the contact's share of the power.
    """
    n = mp.parts.ndof
    M = mp.parts.model.mass
    Ks, kn, c = mp.suspension(designs_si)
    G = mp.parts.G
    phi, z = X[:, :n], X[:, 2 * n:]
    vel = s[:, None, :] * phi
    kin = 0.5 * M[None, :, None] * np.abs(vel) ** 2
    stretch = np.einsum("im,dik->dmk", G, phi) - z
    energy = (kin.sum(axis=1) + 0.5 * np.real(np.einsum("dik,dij,djk->dk", phi.conj(), Ks, phi))
              + 0.5 * (kn[:, :, None] * np.abs(stretch) ** 2).sum(axis=1))
    d_s = np.real(np.einsum("dik,ij,djk->dk", vel.conj(), mp.Cs, vel))
    d_m = (c[:, :, None] * np.abs(s[:, None, :] * z) ** 2).sum(axis=1)
    force = np.einsum("ij,djk->dik", mp.Kc, phi) + np.einsum("ij,djk->dik", mp.Cc, vel)
    p_c = -np.real(np.einsum("dik,dik->dk", vel.conj(), force))
    total = kin.sum(axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = {"s_real": np.real(s), "s_imag": np.imag(s), "freq_hz": np.imag(s) / (2 * np.pi),
               "zeta": np.real(s) / np.abs(s)}
        for col, idx in mp.directions:
            out[col] = kin[:, idx].sum(axis=1) / total
        out["e_w"] = out["e_w_y"] + out["e_w_psi"]
        out["e_f"] = out["e_f_y"] + out["e_f_psi"] + out["e_f_phi"]
        out["e_c"] = out["e_c_y"] + out["e_c_psi"] + out["e_c_phi"]
        rel = np.einsum("ij,djk->dik", mp.rigid, phi)
        out["frame_relative"] = ((M[None, :, None] * np.abs(rel) ** 2).sum(axis=1)
                                 / (M[None, :, None] * np.abs(phi) ** 2).sum(axis=1))
        out["kinematic_ratio"] = np.stack([kinematic_ratio(phi[k], s[k], mp.speed, mp.parts.model.wheelsets)
                                           for k in range(len(s))])
        out["klingel_ratio"] = np.imag(s) / mp.omega_k
        out["zeta_creep"] = p_c / (2 * energy * np.abs(s))
        out["zeta_susp"] = -(d_s + d_m) / (2 * energy * np.abs(s))
        out["creep_power_share"] = np.abs(p_c) / (np.abs(p_c) + d_s + d_m)
    return out


def condition_modes(parts: statespace.SystemParts, designs: np.ndarray, speed_kmh: float, conicity: float,
                    chunk: int = 250) -> pd.DataFrame:
    """The oscillatory modes of every design at one condition (:func:`mode_arrays`), by ``numpy.linalg.eig``.

    Parameters
    ----------
    parts : robusthunt.model.statespace.SystemParts
        The vehicle's parts.
    designs : np.ndarray
        Designs, shape (n, 6), paper units (Table 2).
    speed_kmh : float
        Running speed, km/h.
    conicity : float
        Equivalent conicity λ.
    chunk : int, default 250
        Designs per stacked ``eig`` call (memory only; the result does not depend on it).

    Returns
    -------
    DataFrame
        One row per oscillatory mode (``Im s > OSCILLATORY_TOL * abs(s)``) with :data:`COLUMNS`, a
        ``design`` column (row index into ``designs``) and ``mode`` (0 = the design's least
        damped oscillatory mode), sorted by design, then ζ from the largest.
    """
    speed = float(units.kmh_to_ms(speed_kmh))
    mp = ModeParts(parts, speed, conicity)
    si = units.design_to_si(np.atleast_2d(designs))
    basis = statespace.affine_basis(parts, speed, float(conicity))
    theta = statespace.design_coefficients(si)
    frames = []
    for lo in range(0, len(si), chunk):
        A = np.einsum("dj,jab->dab", theta[lo:lo + chunk], basis)
        w, V = np.linalg.eig(A)
        arr = mode_arrays(mp, si[lo:lo + chunk], w, V)
        keep = np.imag(w) > OSCILLATORY_TOL * np.abs(w)
        design = np.broadcast_to(np.arange(lo, lo + len(w))[:, None], w.shape)
        t = pd.DataFrame({"design": design[keep], **{k: arr[k][keep] for k in COLUMNS}})
        frames.append(t)
    out = pd.concat(frames, ignore_index=True).sort_values(["design", "zeta"], ascending=[True, False],
                                                         kind="stable", ignore_index=True)
    out.insert(1, "mode", out.groupby("design").cumcount())
    return out
