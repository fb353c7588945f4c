"""Counts the events of every FMU's default experiment in Model Exchange and prints a table.

Driver: fmpy's own ME simulation (CVode with fmpy's event handling) on an instance of fmpy's
FMU2Model whose event calls are counted:
* time events: fmi2EnterEventMode calls after initialization where the master reached the
  announced nextEventTime;
* state events: the other fmi2EnterEventMode calls, at a sign change of an event indicator that
  CVode's root finder located or fmi2CompletedIntegratorStep reported;
* step requests: the fmi2CompletedIntegratorStep calls that asked for event mode (fmpy calls it at
  a located root too, so these overlap the state events);
* iterations: fmi2NewDiscreteStates calls, including the event iteration after initialization;
* changed: events after which valuesOfContinuousStatesChanged was reported (a discrete update
  moved a state: wheel lock, pressure clamp, standstill);
* collapses: CVode's warnings that its step size fell below the time resolution ("t + h = t"),
  the mark of a right-hand side that jumps in continuous time without an event (SUNDIALS writes
  them to the C stdout, captured here; it stops repeating them after mxhnil per problem, so this
  is a lower bound);
* the instants of the first few events.

Usage: python scripts/me_events.py [--dist dist] [--tolerance 1e-8] [MODEL ...]
"""

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model


class FMU2CountingModel(FMU2Model):
    """An FMU2Model that counts the Model Exchange event calls the master makes (fmpy loads the
    C functions only for classes whose name starts with FMU2)."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.initialized = False
        self.events = 0
        self.step_events = 0
        self.timed = 0
        self.next_time = None
        self.iterations = 0
        self.changed = 0
        self.last_time = 0.0
        self.instants = []

    def exitInitializationMode(self):
        status = super().exitInitializationMode()
        self.initialized = True
        return status

    def setTime(self, time):
        self.last_time = time
        return super().setTime(time)

    def enterEventMode(self):
        if self.initialized:
            self.events += 1
            self.timed += self.next_time is not None and abs(self.last_time - self.next_time) <= 1e-9 * max(
                1.0, abs(self.next_time))
            if len(self.instants) < 4:
                self.instants.append(self.last_time)
        return super().enterEventMode()

    def newDiscreteStates(self):
        info = super().newDiscreteStates()
        self.iterations += 1
        self.changed += bool(info[3])
        self.next_time = info[5] if info[4] else None
        return info

    def completedIntegratorStep(self, noSetFMUStatePriorToCurrentPoint=True):
        enter, terminate = super().completedIntegratorStep(noSetFMUStatePriorToCurrentPoint)
        self.step_events += bool(enter)
        return enter, terminate


def count(path, tolerance):
    md = read_model_description(str(path))
    unzipped = extract(str(path))
    fmu = FMU2CountingModel(guid=md.guid, unzipDirectory=unzipped,
                        modelIdentifier=md.modelExchange.modelIdentifier, instanceName="events")
    fmu.instantiate()
    started = time.perf_counter()
    with tempfile.TemporaryFile(mode="w+") as captured:
        sys.stdout.flush()
        saved = os.dup(1)
        os.dup2(captured.fileno(), 1)
        try:
            simulate_fmu(unzipped, model_description=md, fmi_type="ModelExchange", solver="CVode",
                         relative_tolerance=tolerance,
                         output_interval=float(md.defaultExperiment.stepSize),
                         fmu_instance=fmu, record_events=False)
        finally:
            os.dup2(saved, 1)
            os.close(saved)
        captured.seek(0)
        collapses = sum("t + h = t" in line for line in captured)
    seconds = time.perf_counter() - started
    fmu.freeInstance()
    return {
        "model": md.modelName,
        "stop": float(md.defaultExperiment.stopTime),
        "states": md.numberOfContinuousStates,
        "indicators": md.numberOfEventIndicators,
        "time events": fmu.timed,
        "state events": fmu.events - fmu.timed,
        "step requests": fmu.step_events,
        "iterations": fmu.iterations,
        "changed": fmu.changed,
        "collapses": collapses,
        "seconds": seconds,
        "first": ", ".join(f"{t:.6g}" for t in fmu.instants),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("models", nargs="*", help="model identifiers (default: every FMU in --dist)")
    parser.add_argument("--dist", default=Path(__file__).resolve().parents[1] / "dist", type=Path)
    parser.add_argument("--tolerance", default=1e-8, type=float, help="CVode relative tolerance")
    args = parser.parse_args()
    paths = [args.dist / f"{m}.fmu" for m in args.models] or sorted(args.dist.glob("*.fmu"))
    columns = ["model", "stop", "states", "indicators", "time events", "state events", "step requests", "iterations",
               "changed", "collapses", "seconds", "first"]
    print(" | ".join(columns))
    print(" | ".join("---" for _ in columns))
    for path in paths:
        row = count(path, args.tolerance)
        cells = [f"{row[c]:.1f}" if c == "seconds" else f"{row[c]:g}" if c == "stop" else str(row[c])
                 for c in columns]
        print(" | ".join(cells), flush=True)


if __name__ == "__main__":
    main()
