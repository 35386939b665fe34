"""Where the examples find the repository's robot, plant and map files."""
from pathlib import Path

FIXTURES = Path(__file__).resolve().parents[2] / "fixtures"
MAP = str(FIXTURES / "maps" / "open_floor.yaml")


def robot(name):
    return str(FIXTURES / "robots" / f"{name}.yaml")


def plant(name):
    return str(FIXTURES / "plants" / f"{name}.yaml")


def miswired_plants(drivetrain):
    """Every mis-wired plant of fixtures/plants/ for the drivetrain, by name."""
    return sorted(p.stem for p in (FIXTURES / "plants").glob(f"{drivetrain}_miswired_*.yaml"))
