// Solid-only runs: the SolidModel driven by a prescribed surface pressure (solid.load) behind the
// driver's PhysicsModel interface, and the solid output helpers coupled runs reuse.
#pragma once

#include "diagnostics/solid_diagnostics.hpp"
#include "io/case_options.hpp"
#include "io/vtk.hpp"
#include "run/physics_model.hpp"
#include "run/solid_history.hpp"
#include "solid/solid_model.hpp"
#include "waveform/waveform.hpp"

namespace shockfrac::run {

/// A solid probe field at x (NaN outside the body or for a fluid field).
double solid_probe(const solid::SolidModel& model, std::string_view field,
                   const std::array<double, 3>& x);

/// A snapshot's point and cell fields (views of `f`; only those in `only` unless it is empty).
struct SolidVtkFields {
  std::vector<io::VtkField> points, cells;
};
SolidVtkFields solid_vtk_fields(const solid::SolidFields& f, Geometry geometry,
                                const std::vector<std::string>& only);
/// Writes one .vtu of `f` at simulated time `time`.
void write_solid_vtu(const solid::SolidFields& f, Geometry geometry, double time,
                     const std::filesystem::path& path, const std::vector<std::string>& only);

/// Writes fields/solid_NNNN.vtu (displacement, velocity, stress, sigma1, D, eroded, sigma_star;
/// only those in `only` unless it is empty: output.fields).
WrittenField write_solid_fields(const solid::SolidModel& model, const std::filesystem::path& dir,
                                int index, const std::vector<std::string>& only = {});

/// The solid of a case, with the damage of the previous shot when one is carried.
solid::SolidModel make_solid(const io::CaseOptions& options, const solid::DamageHistory* carried);

/// The summary's solid, damage, stress and fracture blocks (design.md 5); returns the summary
/// they were written from.
diagnostics::SolidSummary summarize_solid(const solid::SolidModel& model, nlohmann::json& summary);

class SolidRun : public PhysicsModel {
public:
  /// `carried`: the damage of the previous shot (physics.md 6.4), or null.
  explicit SolidRun(const io::CaseOptions& options, const solid::DamageHistory* carried = nullptr);

  double time() const override { return model_.time(); }
  double stable_dt() const override { return model_.stable_dt(); }
  void advance(double dt) override;
  std::vector<std::string> history_columns() const override { return solid_history_columns(); }
  std::vector<double> history_values() const override { return solid_history_values(model_); }
  double probe(std::string_view field, const std::array<double, 3>& x) const override {
    return solid_probe(model_, field, x);
  }
  std::vector<WrittenField> write_fields(const std::filesystem::path& dir,
                                         int index) const override {
    return {write_solid_fields(model_, dir, index, vtk_fields_)};
  }
  void summarize(nlohmann::json& summary) const override;
  void save_state(core::StateArchive& archive) const override;
  void restore_state(const core::StateArchive& archive) override;
  SolidLayout solid_layout() const override { return {"whole", {}, {}}; }
  double solid_element_steps() const override { return element_steps_; }
  TimeShares time_shares() const override { return {0, solid_seconds_, 0, 0}; }
  std::optional<solid::DamageHistory> damage_history() const override {
    return model_.damage_history();
  }

private:
  solid::SolidModel model_;
  waveform::Waveform load_;
  std::string faces_;
  std::vector<std::string> vtk_fields_; // output.fields
  double element_steps_ = 0, solid_seconds_ = 0;
};

} // namespace shockfrac::run
