#pragma once
// What the picking loop drives: a camera over the table and an arm that executes steps,
// either the simulated cell (SimulatedCell) or a user's robot (Python's
// mog.pick(cell=...)).

#include <optional>

#include "mog/model/observation.hpp"
#include "mog/pick/picker.hpp"

namespace mog::pick {

/// A camera and an arm. run_picking(Cell&, ...) observes, asks its Picker for a step,
/// has the cell execute it, reports what it did, until the Picker gives no step.
class Cell {
 public:
  Cell() = default;
  Cell(const Cell&) = delete;
  Cell& operator=(const Cell&) = delete;
  virtual ~Cell() = default;

  /// The table as the camera sees it now (poses in the table frame). Throws InputError
  /// when the camera gives no valid observation: the run stops (StopReason::observation).
  virtual model::ResolvedObservation observe() = 0;
  /// Executes `step` and says what it did; nothing when the arm cannot tell (the next
  /// observation then shows it).
  virtual std::optional<StepReport> execute(const Step& step) = 0;
};

}  // namespace mog::pick
