"""Notebook-style walk-through: load a world, ground a command, run it, plot the trajectory.

    PYTHONPATH=build/python python3 examples/python_grounder/plot_run.py [WORLD] [OUT.png]
"""

import sys

import matplotlib

matplotlib.use("Agg")  # write a file; no display needed
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import strata  # noqa: E402

world_file = sys.argv[1] if len(sys.argv) > 1 else "examples/python_grounder/cleanup_bow.yaml"
out = sys.argv[2] if len(sys.argv) > 2 else "trajectory.png"
command = "take the chair to the blue room"

world = strata.World(world_file)
for hypothesis in world.ground(command, k=3):
    print(f"{hypothesis.probability:.3f}  {hypothesis.goal}")
report = world.run(command=command)
print("reached" if report["reached"] else f"not reached: {report.get('failure')}",
      f"in {report['steps']} steps:", " ".join(report["actions"]))

layout = world.map()
cell = layout["cell_size_m"]
figure, axes = plt.subplots(figsize=(5, 5))
for room in layout["rooms"]:
    top, left, bottom, right = room["bounds"]
    axes.add_patch(patches.Rectangle((left * cell, bottom * cell), (right - left + 1) * cell,
                                     (top - bottom + 1) * cell, color=room["colour"], alpha=0.25))
xs, ys, _ = zip(*world.trajectory())
axes.plot(xs, ys, "k.-", label="agent")
axes.set_xlim(0, layout["width"] * cell)
axes.set_ylim(0, layout["height"] * cell)
axes.set_aspect("equal")
axes.set_title(command)
axes.legend()
figure.savefig(out, dpi=100)
print("wrote", out)
