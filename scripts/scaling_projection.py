#!/usr/bin/env python3
"""The paper-resolution 3D slice on 64 and 512 ranks (docs/scaling.md): a cost model.

Time per fluid step = compute / cores (per-cell and per-element costs measured here) + messages
(latency + bytes / bandwidth, assumed for a cluster network) + the slowest rank's excess (the
coupling done only by the ranks whose fluid box meets the wetted surface). Two layouts: the solid
replicated on every rank (each rank steps the whole solid on its threads), and the solid
partitioned (each rank steps 1/P of it). Prints a Markdown table.
Usage: scripts/scaling_projection.py
"""
import math

# Measured on the project's 2-core machine (docs/user-guide.md section 8, docs/scaling.md).
FLUID_NS = 85.0          # core-ns per cell and RK stage, MP5 + HLLC, 3D, FIVER fluxes included
SOLID_NS = 90.0          # core-ns per tet4 and solid step, nonlocal damage (coupled validation-3d, 2 threads)
COUPLING_SHARE = 0.18    # intersector + load transfer over fluid + solid (3D slice, h = 0.1 mm)
BYTES_PER_CELL = 232.0   # fluid memory per cell (shockfrac check)
BYTES_PER_TET = 910.0    # solid memory per tet (3D slice run: peak RSS minus the fluid)
HALO_BYTES = {64: 1.47e6, 512: 0.53e6}  # most cells a rank sends per stage x 40 bytes
HALO_CELLS_GRID = 9.80e6  # ... for the slice at fluid h = 0.05 mm (shockfrac check --ranks)
STAGES = 4               # RK4
# The paper's resolution (issue 14): fluid h = 0.05 mm, solid h = 0.03 mm, 10 us.
CELLS, TETS = 16e6, 6e6
FLUID_STEPS = 1900       # 947 at h = 0.1 mm, the step halves with h
SUBSTEPS = 6.5           # solid steps per fluid step: 3.9 at solid h = 0.1 mm, times 0.1 / 0.03
WETTED_FACES = 150e3     # 13,456 at h = 0.1 mm, times (0.1 / 0.03)^2
COUPLING_RANKS = 0.375   # share of the boxes meeting the body (6 of 16 x-slabs)

# Assumed for a cluster network (InfiniBand HDR class, one rank per core).
LATENCY = 2e-6           # s per message
BANDWIDTH = 10e9         # bytes/s per rank
THREAD_EFFICIENCY = 0.8  # of the solid step on t threads (measured 1.15-1.59 on 2 threads here)


def allreduce(nbytes, ranks):
    return math.log2(ranks) * LATENCY + 2 * nbytes / BANDWIDTH


def step_time(ranks, threads, partitioned):
    cores = ranks * threads
    fluid = CELLS * STAGES * FLUID_NS * 1e-9 / cores
    solid_work = TETS * SUBSTEPS * SOLID_NS * 1e-9
    coupling_work = COUPLING_SHARE * (CELLS * STAGES * FLUID_NS + TETS * SUBSTEPS * SOLID_NS) * 1e-9
    scale = CELLS / HALO_CELLS_GRID  # halo area grows as (cells per rank)^(2/3)
    halo_bytes = HALO_BYTES[ranks] * scale ** (2 / 3)
    halo = STAGES * (6 * LATENCY + halo_bytes / BANDWIDTH)
    reductions = 2 * allreduce(8, ranks)  # the time step, the stop/checkpoint vote
    coupling = coupling_work / (cores * COUPLING_RANKS)  # on the ranks that meet the body
    if partitioned:
        solid = solid_work / cores
        nodes_per_part = TETS * 0.175 / ranks
        shared = 6 * nodes_per_part ** (2 / 3) * 3 * 8  # bytes of a part's surface nodes
        solid_msgs = SUBSTEPS * (10 * LATENCY + shared / BANDWIDTH + allreduce(8, ranks))
        loads = 0.0  # gathered to the owners within the coupling exchange (small: the surface)
    else:
        solid = solid_work / (threads * (THREAD_EFFICIENCY if threads > 1 else 1.0))
        solid_msgs = 0.0
        loads = allreduce(WETTED_FACES * 3 * 3 * 8, ranks)  # loads summed over the boxes
    total = fluid + solid + coupling + halo + reductions + solid_msgs + loads
    memory = CELLS / ranks * BYTES_PER_CELL + TETS * BYTES_PER_TET / (ranks if partitioned else 1)
    return dict(total=total, fluid=fluid, solid=solid, coupling=coupling,
                comm=halo + reductions + solid_msgs + loads, memory=memory)


def main():
    serial = (CELLS * STAGES * FLUID_NS + TETS * SUBSTEPS * SOLID_NS) * 1e-9 * (1 + COUPLING_SHARE)
    print(f"one core: {serial:.2f} s per fluid step, {serial * FLUID_STEPS / 3600:.1f} core-hours")
    print("| solid | ranks x threads | s per step | of which messages | wall for 10 us "
          "| core-hours | efficiency | memory per rank |")
    print("|---|---|---|---|---|---|---|---|")
    for partitioned in (False, True):
        for ranks, threads in ((64, 1), (512, 1), (64, 8)):
            t = step_time(ranks, threads, partitioned)
            cores = ranks * threads
            wall = t["total"] * FLUID_STEPS
            print(f"| {'partitioned' if partitioned else 'replicated'} | {ranks} x {threads} "
                  f"| {t['total']:.3f} | {t['comm'] * 1e3:.2f} ms | {wall / 60:.1f} min "
                  f"| {wall * cores / 3600:.1f} | {serial / (t['total'] * cores):.2f} "
                  f"| {t['memory'] / 1e9:.2f} GB |")


if __name__ == "__main__":
    main()
