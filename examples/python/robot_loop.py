"""needlesteer.Controller in a robot's loop, with the robot replaced by a small plant
written here: it moves the needle exactly along the commanded helix (needlesteer.helix)
and images the tip with 1 % r of position noise. Lengths in units of r.

    python examples/python/robot_loop.py
"""

import numpy as np

import needlesteer as ns


class Plant:
    """A needle in rigid tissue: the true tip pose, moved by each command."""

    def __init__(self, seed=0):
        self.pose = np.eye(4)
        self.rng = np.random.default_rng(seed)

    def image(self, noise=0.01):
        seen = self.pose.copy()
        seen[:3, 3] += self.rng.normal(0.0, noise, 3)
        return seen

    def execute(self, twist_rate, insertion):
        r, p = ns.helix(twist_rate, insertion)
        move = np.eye(4)
        move[:3, :3], move[:3, 3] = r, p
        self.pose = self.pose @ move


def main():
    target = np.array([0.5, -1.0, 3.0])
    plant, controller = Plant(), ns.Controller()
    iterations = 0
    while True:
        out = controller.step(plant.image(), target)
        if isinstance(out, ns.Done):
            break
        plant.execute(out.twist_rate, out.insertion)
        iterations += 1
    error = np.linalg.norm(plant.pose[:3, 3] - target)
    print(f"{out.termination} after {iterations} iterations: true error {100 * error:.2f} % r")


if __name__ == "__main__":
    main()
