// An electro-hydraulic joint of the MHT: voltage -> proportional valve -> flow -> joint rate.
//
// Valve: the spool's commanded opening u is the dead-banded, saturated voltage,
//   u = sign(V) min(1, (|V| - V_db) / (V_rail - V_db)) for |V| > V_db, else 0,
// and the spool follows it as a first-order lag of bandwidth f_v (tau = 1 / (2 pi f_v)).
// Flow: a critically lapped four-way valve (Merritt, "Hydraulic Control Systems", 1967,
// ch. 5; Jelali & Kroll, "Hydraulic Servo-systems", 2003, eq. 3.30): through the metering
// orifices, with the load pressure p_L normalised by the supply pressure (p = p_L / p_s,
// |p| <= 1 with cross-port relief at the supply pressure),
//   q = q_max x sqrt(1 - sign(x) p)
// and an internal leakage across the actuator proportional to the load pressure,
//   q_leak = C_l p_L.
// Divided by the actuator's displacement this is the joint rate,
//   qdot = w_0 x sqrt(1 - sign(x) p) - w_leak p,
// with w_0 the no-load rate at full opening and w_leak the leakage rate at stall load. The
// load pressure is the torque the actuator delivers over its stall torque (p_s times the
// displacement): p = tau / tau_stall. A load that helps the motion (sign(x) p < 0) speeds
// the joint up; a load at stall stops it; a closed valve (x = 0) holds the joint and lets it
// creep only at the leakage rate, w_leak |p|.
#pragma once

namespace mht::sim {

struct ValveParams {
    double rail_v;        // V, the supply rail: full opening (the firmware clamps to +-12 V)
    double dead_band_v;   // V, below which the spool's overlap passes no flow
    double bandwidth_hz;  // spool response, -3 dB of the first-order lag
};

struct HydraulicParams {
    ValveParams valve;
    double no_load_rate_radps;  // w_0: rate at full opening, no load
    double stall_torque_nm;     // tau_stall: supply pressure x displacement
    double leak_rate_radps;     // w_leak: creep rate at stall load, valve closed
};

// The spool's commanded opening for a voltage, -1..1 (NaN -> 0).
double valve_command(double volts, const ValveParams& valve);

// One joint's spool position, lagging its command.
class ValveSpool {
public:
    // Advances the spool by dt towards the command for `volts`; returns the new opening.
    double advance(double volts, const ValveParams& valve, double dt_s);
    double opening() const { return opening_; }

private:
    double opening_ = 0.0;
    double alpha_dt_ = -1.0, alpha_bw_ = -1.0, alpha_ = 0.0;
};

// Joint rate for a spool opening x (-1..1) and a normalised load pressure p (the delivered
// torque over the stall torque; clamped to the relief, |p| <= 1).
double hydraulic_rate(const HydraulicParams& h, double opening, double pressure);

// The inverse for a given rate: the normalised pressure at which the actuator turns at
// `rate_radps` with opening x, clamped to the relief (+-1). Rate decreases strictly with the
// pressure, so the answer is unique.
double hydraulic_pressure_for_rate(const HydraulicParams& h, double opening, double rate_radps);

}  // namespace mht::sim
