"""OUT/report.md of tools/tune: the run, the objective before and after, the values, each
run's cost."""
import os
import time

import objective as obj


def _cost_rows(figures):
    rows = []
    for fig in sorted(figures, key=lambda g: (g["scenario"], g["calibration"], g["seed"])):
        cost, _ = obj.run_cost(fig)
        settle = fig["settle_time_s"]
        rows.append(f"| {fig['scenario']} | {fig['calibration']} | {fig['seed']} | {fig['max_range_error_m']:.3f} | "
                    f"{fig['max_bearing_error_deg']:.2f} | {'never' if settle is None else f'{settle:.2f}'} | "
                    f"{fig['standstill_rms_radps'] if fig['standstill_rms_radps'] is None else round(fig['standstill_rms_radps'], 4)} | "
                    f"{cost:.3f} |")
    return rows


def write(path, argv, search, variables, params, before, after, workers, where, manifest, interrupted):
    wall = time.time() - search.start
    lines = ["# Enhanced follower tuning", "",
             f"`{' '.join(['tools/tune'] + argv[1:])}`", "",
             f"- evaluations: {search.evals} ({search.total} planned){' - interrupted' if interrupted else ''}; "
             f"runs per evaluation: {len(after[1])}; wall time {wall:.0f} s; Dask {where}, {workers} workers",
             f"- tuning set: {len(manifest['paths'])} paths, seeds {manifest['seeds']}; calibrations "
             f"{search.args.calibrations}; seeds {search.args.seeds}",
             f"- objective: defaults {before[0]:.4f} -> best {after[0]:.4f}", "",
             "## Objective", "", obj.describe(), "",
             "## Values", "", "| parameter | tuned | default | bounds | scale |", "|---|---|---|---|---|"]
    for v in variables:
        lines.append(f"| {v.name} | {params[v.name]:.6g} | {v.default:.6g} | [{v.lo:g}, {v.hi:g}] {v.unit} | "
                     f"{'log' if v.log else 'linear'} |")
    head = ["| path | calibration | seed | max range err (m) | max bearing err (deg) | settle (s) | "
            "standstill RMS (rad/s) | cost |", "|---|---|---|---|---|---|---|---|"]
    lines += ["", "## Runs at the defaults", ""] + head + _cost_rows(before[1])
    lines += ["", "## Runs at the best point", ""] + head + _cost_rows(after[1])
    text = "\n".join(lines) + "\n"
    with open(path, "w") as f:
        f.write(text)
    return text[:text.index("## Objective")].rstrip() + f"\n\nwrote {os.path.dirname(path)}/params.json, report.md, history.json"
