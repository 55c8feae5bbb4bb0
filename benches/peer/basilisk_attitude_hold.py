#!/usr/bin/env python3
"""Basilisk peer run of `scenarios/bench_attitude_cmg.toml` (issue 3), for a real-time factor.

Model (Basilisk 2.12.1):
  * spacecraft.Spacecraft, RK4 (svIntegratorRK4, Basilisk's default, set explicitly),
    dynamics task at 0.125 s. Mass 1000 kg, inertia diag(1200, 1000, 800) kg m^2 about the
    CM, all on the hub (balanced wheels carry no mass properties of their own in 2.12).
  * Earth gravity: point mass + J2 through sphericalHarmonicsGravityModel (degree 2, only
    C20 = -J2/sqrt(5) non-zero), mu = 3.986004418e14 m^3/s^2, R = 6378137 m, J2 = EGM96,
    which are the constants the Rust simulator uses. No SPICE, so Earth's frame is
    inertial; J2 is zonal, so the Earth's rotation doesn't matter.
  * Gravity-gradient torque (GravityGradientEffector), which the Rust scenario applies by
    default (spacecraft.gravity_gradient = true).
  * Circular orbit a = 6378.137 km + 600 km, i = 97.8 deg, RAAN = 331.36 deg, argument of
    latitude 0 at t = 0.
  * Initial attitude 10 deg about body (1,1,1)/sqrt(3) off the Hill frame (x radial,
    z orbit normal), body rate = the Hill frame's rate (no relative rate), wheels at rest.
  * Actuators: 4 reaction wheels (Honeywell HR14, 25 N m s, 0.2 N m, friction off,
    balanced) in a pyramid with spin axes (+-1, +-1, 1)/sqrt(3), in reactionWheelStateEffector.
  * Sensors: simpleNav with no errors, in the dynamics task (0.125 s).
  * Flight software task at 0.25 s: hillPoint -> attTrackingError -> mrpFeedback (K, P,
    no integral term, RW gyroscopic terms on) -> rwMotorTorque (3 control axes, 4 wheels).
  * Log: a recorder on attTrackingError.attGuidOutMsg with samplingTime 0.25 s.

Only SimBaseClass.ExecuteSimulation() is timed (time.perf_counter, wall clock; the
process's CPU time over the same call, time.process_time, is printed beside it so that a
run slowed by other load on the machine shows as wall >> CPU). Building and
InitializeSimulation() are not timed. Each repeat builds a fresh simulation.
"""

from __future__ import annotations

import argparse
import math
import platform
import statistics
import sys
import time

import numpy as np
from Basilisk.architecture import messaging
from Basilisk.fswAlgorithms import attTrackingError, hillPoint, mrpFeedback, rwMotorTorque
from Basilisk.simulation import (
    GravityGradientEffector,
    reactionWheelStateEffector,
    simpleNav,
    spacecraft,
    sphericalHarmonicsGravityModel,
    svIntegrators,
)
from Basilisk.utilities import (
    RigidBodyKinematics as rbk,
    SimulationBaseClass,
    macros,
    orbitalMotion,
    simIncludeGravBody,
    simIncludeRW,
)

# --- benchmark definition (scenarios/bench_attitude_cmg.toml) -------------------------
DURATION_S = 5800.0
DT_DYN_S = 0.125
DT_FSW_S = 0.25
LOG_EVERY_S = 0.25
MASS_KG = 1000.0
INERTIA = np.diag([1200.0, 1000.0, 800.0])
ALTITUDE_M = 600e3
INCLINATION_DEG = 97.8
RAAN_DEG = 331.36
ARG_LAT_DEG = 0.0
OFFSET_AXIS = np.array([1.0, 1.0, 1.0]) / math.sqrt(3.0)
OFFSET_ANGLE_DEG = 10.0
SETTLE_AFTER_S = 600.0

# Constants of the Rust simulator (crates/sim/src/env).
MU = 3.986004418e14
R_EQ = 6378137.0
J2 = 1.08262668355315e-3

# --- choices of this peer model -------------------------------------------------------
RW_TYPE = "Honeywell_HR14"
RW_H_MAX = 25.0  # N m s, as h_g of the CMG cluster
GS_HATS = [np.array(v) / math.sqrt(3.0) for v in ([1, 1, 1], [-1, 1, 1], [-1, -1, 1], [1, -1, 1])]
# mrpFeedback: small-angle closed loop I th'' = -(K/4) th - P th'. With I ~ 1000 kg m^2:
# w_n = 0.03 rad/s (K = 4 I w_n^2), zeta = 1 (P = 2 I w_n).
K_GAIN = 3.6
P_GAIN = 60.0


def earth_j2(grav_factory: simIncludeGravBody.gravBodyFactory):
    earth = grav_factory.createEarth()
    earth.isCentralBody = True
    earth.mu = MU
    earth.radEquator = R_EQ
    sh = sphericalHarmonicsGravityModel.SphericalHarmonicsGravityModel()
    sh.muBody = MU
    sh.radEquator = R_EQ
    sh.maxDeg = 2
    sh.cBar = [[1.0], [0.0, 0.0], [-J2 / math.sqrt(5.0), 0.0, 0.0]]
    sh.sBar = [[0.0], [0.0, 0.0], [0.0, 0.0, 0.0]]
    earth.gravityModel = sh
    return earth


def initial_state():
    """r, v (m, m/s, inertial), sigma_BN and omega_BN_B of the benchmark's start."""
    oe = orbitalMotion.ClassicElements()
    oe.a = R_EQ + ALTITUDE_M
    oe.e = 0.0
    oe.i = INCLINATION_DEG * macros.D2R
    oe.Omega = RAAN_DEG * macros.D2R
    oe.omega = 0.0
    oe.f = ARG_LAT_DEG * macros.D2R
    r, v = orbitalMotion.elem2rv(MU, oe)
    r, v = np.array(r), np.array(v)
    o1 = r / np.linalg.norm(r)
    h = np.cross(r, v)
    o3 = h / np.linalg.norm(h)
    o2 = np.cross(o3, o1)
    dcm_hn = np.array([o1, o2, o3])  # [HN]
    omega_hn_h = np.array([0.0, 0.0, np.linalg.norm(h) / np.dot(r, r)])
    # Body = Hill frame rotated by OFFSET_ANGLE about OFFSET_AXIS: [BH] from the PRV.
    dcm_bh = rbk.PRV2C(OFFSET_AXIS * OFFSET_ANGLE_DEG * macros.D2R)
    dcm_bn = dcm_bh @ dcm_hn
    sigma_bn = rbk.C2MRP(dcm_bn)
    omega_bn_b = dcm_bh @ omega_hn_h
    return r, v, sigma_bn, omega_bn_b


def build():
    sim = SimulationBaseClass.SimBaseClass()
    proc = sim.CreateNewProcess("proc")
    dyn_task, fsw_task = "dynTask", "fswTask"
    proc.addTask(sim.CreateNewTask(dyn_task, macros.sec2nano(DT_DYN_S)), 100)
    proc.addTask(sim.CreateNewTask(fsw_task, macros.sec2nano(DT_FSW_S)), 50)

    # Balanced wheels in bsk 2.12 add no mass properties of their own (the effector's
    # effProps stay zero; only the Js gs gs^T coupling enters the hub equations), so the
    # hub carries the spacecraft's total mass and inertia, wheels included.
    rw_factory = simIncludeRW.rwFactory()
    for gs in GS_HATS:
        rw_factory.create(RW_TYPE, gs.tolist(), maxMomentum=RW_H_MAX, RWModel=messaging.BalancedWheels)

    sc = spacecraft.Spacecraft()
    sc.ModelTag = "bsk-sat"
    sc.hub.mHub = MASS_KG
    sc.hub.r_BcB_B = [[0.0], [0.0], [0.0]]
    sc.hub.IHubPntBc_B = INERTIA.tolist()
    integrator = svIntegrators.svIntegratorRK4(sc)
    sc.setIntegrator(integrator)
    r, v, sigma_bn, omega_bn_b = initial_state()
    sc.hub.r_CN_NInit = r.reshape(3, 1).tolist()
    sc.hub.v_CN_NInit = v.reshape(3, 1).tolist()
    sc.hub.sigma_BNInit = np.reshape(sigma_bn, (3, 1)).tolist()
    sc.hub.omega_BN_BInit = omega_bn_b.reshape(3, 1).tolist()
    sim.AddModelToTask(dyn_task, sc, None, 10)

    grav_factory = simIncludeGravBody.gravBodyFactory()
    earth = earth_j2(grav_factory)
    grav_factory.addBodiesTo(sc)

    # Gravity-gradient torque: on by default in the Rust scenario (spacecraft.gravity_gradient).
    gg = GravityGradientEffector.GravityGradientEffector()
    gg.ModelTag = "gravityGradient"
    gg.addPlanetName(earth.planetName)
    sc.addDynamicEffector(gg)
    sim.AddModelToTask(dyn_task, gg, None, 11)

    rw_eff = reactionWheelStateEffector.ReactionWheelStateEffector()
    rw_eff.ModelTag = "rwCluster"
    rw_factory.addToSpacecraft(sc.ModelTag, rw_eff, sc)
    sim.AddModelToTask(dyn_task, rw_eff, None, 9)

    nav = simpleNav.SimpleNav()  # no PMatrix / walkBounds: no errors
    nav.ModelTag = "simpleNav"
    nav.scStateInMsg.subscribeTo(sc.scStateOutMsg)
    sim.AddModelToTask(dyn_task, nav, None, 8)

    # Flight software.
    veh = messaging.VehicleConfigMsgPayload()
    veh.ISCPntB_B = INERTIA.flatten().tolist()
    veh_msg = messaging.VehicleConfigMsg().write(veh)
    rw_params_msg = rw_factory.getConfigMessage()

    hill = hillPoint.hillPoint()
    hill.ModelTag = "hillPoint"
    hill.transNavInMsg.subscribeTo(nav.transOutMsg)
    sim.AddModelToTask(fsw_task, hill, None, 10)

    att_err = attTrackingError.attTrackingError()
    att_err.ModelTag = "attTrackingError"
    att_err.attNavInMsg.subscribeTo(nav.attOutMsg)
    att_err.attRefInMsg.subscribeTo(hill.attRefOutMsg)
    sim.AddModelToTask(fsw_task, att_err, None, 9)

    ctrl = mrpFeedback.mrpFeedback()
    ctrl.ModelTag = "mrpFeedback"
    ctrl.K = K_GAIN
    ctrl.P = P_GAIN
    ctrl.Ki = -1.0  # no integral feedback
    ctrl.guidInMsg.subscribeTo(att_err.attGuidOutMsg)
    ctrl.vehConfigInMsg.subscribeTo(veh_msg)
    ctrl.rwParamsInMsg.subscribeTo(rw_params_msg)
    ctrl.rwSpeedsInMsg.subscribeTo(rw_eff.rwSpeedOutMsg)
    sim.AddModelToTask(fsw_task, ctrl, None, 8)

    alloc = rwMotorTorque.rwMotorTorque()
    alloc.ModelTag = "rwMotorTorque"
    alloc.controlAxes_B = [1, 0, 0, 0, 1, 0, 0, 0, 1]
    alloc.vehControlInMsg.subscribeTo(ctrl.cmdTorqueOutMsg)
    alloc.rwParamsInMsg.subscribeTo(rw_params_msg)
    sim.AddModelToTask(fsw_task, alloc, None, 7)
    rw_eff.rwMotorCmdInMsg.subscribeTo(alloc.rwMotorTorqueOutMsg)

    log = att_err.attGuidOutMsg.recorder(macros.sec2nano(LOG_EVERY_S))
    sim.AddModelToTask(fsw_task, log)
    mass_log = sc.scMassOutMsg.recorder(macros.sec2nano(DURATION_S))
    sim.AddModelToTask(dyn_task, mass_log)

    # Keep every SWIG object alive for the run.
    keep = (sc, integrator, grav_factory, gg, rw_factory, rw_eff, nav, hill, att_err, ctrl, alloc,
            veh_msg, rw_params_msg)
    return sim, log, mass_log, keep


def err_deg(sigma: np.ndarray) -> np.ndarray:
    return np.degrees(4.0 * np.arctan(np.linalg.norm(sigma, axis=1)))


def run_once():
    sim, log, mass_log, keep = build()
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(DURATION_S))
    c0 = time.process_time()
    t0 = time.perf_counter()
    sim.ExecuteSimulation()
    wall = time.perf_counter() - t0
    cpu = time.process_time() - c0
    t = log.times() * macros.NANO2SEC
    e = err_deg(np.asarray(log.sigma_BR))
    settled = e[t >= SETTLE_AFTER_S]
    m = float(np.asarray(mass_log.massSC)[0])
    j = np.asarray(mass_log.ISC_PntB_B)[0].reshape(3, 3)
    del keep
    return {
        "wall": wall,
        "cpu": cpu,
        "rtf": DURATION_S / wall,
        "t_end": float(t[-1]),
        "samples": len(t),
        "e0": float(e[0]),
        "e_final": float(e[-1]),
        "e_max_settled": float(settled.max()),
        "mass": m,
        "inertia_diag": np.diag(j),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="number of timed runs (default 3)")
    args = ap.parse_args(argv)
    if args.repeat < 1:
        ap.error("--repeat must be >= 1")

    from Basilisk import __version__ as bsk_version

    print(f"Python {platform.python_version()}, bsk {bsk_version}, numpy {np.__version__}, "
          f"{platform.machine()}")
    rtfs, cpu_rtfs = [], []
    for i in range(args.repeat):
        r = run_once()
        rtfs.append(r["rtf"])
        cpu_rtfs.append(DURATION_S / r["cpu"])
        if i == 0:
            print(f"mass {r['mass']:.3f} kg, inertia diag {np.round(r['inertia_diag'], 6).tolist()} kg m^2, "
                  f"{r['samples']} attitude-error samples up to t = {r['t_end']:.2f} s, "
                  f"error at t = 0: {r['e0']:.4f} deg")
        print(f"run {i + 1}: ExecuteSimulation wall {r['wall']:.3f} s (CPU {r['cpu']:.3f} s), "
              f"RTF {r['rtf']:.1f}, "
              f"final attitude error {r['e_final']:.3e} deg, "
              f"max error after {SETTLE_AFTER_S:.0f} s {r['e_max_settled']:.3e} deg")
    print(f"median RTF over {args.repeat} run(s): {statistics.median(rtfs):.1f} "
          f"({DURATION_S:.0f} s simulated); on CPU time: {statistics.median(cpu_rtfs):.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
