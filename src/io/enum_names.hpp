// Internal to io/case*: the one name table of every enum a case file spells out, read by the case
// reader and written by the resolved-case writer (design.md rule 9: strings for choices).
#pragma once

#include "core/geometry.hpp"
#include "coupling/coupling_options.hpp"
#include "fluid/fluid_options.hpp"
#include "io/case_options.hpp"
#include "solid/solid_options.hpp"
#include "waveform/waveform_spec.hpp"

#include <span>
#include <utility>

namespace shockfrac::io::detail {

template <class E>
using NameTable = std::span<const std::pair<const char*, E>>;

/// The name of `value` in `table` ("?" if absent).
template <class E>
const char* name_of(NameTable<E> table, E value) {
  for (const auto& [name, v] : table)
    if (v == value) return name;
  return "?";
}

inline constexpr std::pair<const char*, SolidRanks> solid_ranks_names[] = {
    {"partitioned", SolidRanks::partitioned}, {"replicated", SolidRanks::replicated}};

inline constexpr std::pair<const char*, Geometry> geometry_names[] = {
    {"1d", Geometry::one_d},
    {"2d", Geometry::two_d},
    {"axisymmetric", Geometry::axisymmetric},
    {"3d", Geometry::three_d}};

inline constexpr std::pair<const char*, waveform::Interpolation> interpolation_names[] = {
    {"spline", waveform::Interpolation::spline}, {"linear", waveform::Interpolation::linear}};
inline constexpr std::pair<const char*, waveform::RadialProfile> radial_profile_names[] = {
    {"none", waveform::RadialProfile::none},
    {"lithotripter_focal", waveform::RadialProfile::lithotripter_focal}};
inline constexpr std::pair<const char*, waveform::IncidentVelocity> incident_velocity_names[] = {
    {"simple_wave", waveform::IncidentVelocity::simple_wave},
    {"linear", waveform::IncidentVelocity::linear}};

inline constexpr std::pair<const char*, fluid::CavitationModel> cavitation_model_names[] = {
    {"cutoff", fluid::CavitationModel::cutoff}, {"none", fluid::CavitationModel::none}};
inline constexpr std::pair<const char*, fluid::FluxScheme> flux_scheme_names[] = {
    {"hllc", fluid::FluxScheme::hllc},
    {"exact", fluid::FluxScheme::exact},
    {"roe", fluid::FluxScheme::roe}};
inline constexpr std::pair<const char*, fluid::Limiter> limiter_names[] = {
    {"none", fluid::Limiter::none},         {"minmod", fluid::Limiter::minmod},
    {"van_leer", fluid::Limiter::van_leer}, {"mc", fluid::Limiter::mc},
    {"superbee", fluid::Limiter::superbee}, {"mp5", fluid::Limiter::mp5}};
inline constexpr std::pair<const char*, fluid::Integrator> integrator_names[] = {
    {"rk4", fluid::Integrator::rk4}, {"ssprk3", fluid::Integrator::ssprk3}};
inline constexpr std::pair<const char*, fluid::FarField> far_field_names[] = {
    {"non_reflecting", fluid::FarField::non_reflecting}, {"outflow", fluid::FarField::outflow}};
/// fluid.boundary.lateral: the sides parallel to the axis.
inline constexpr std::pair<const char*, fluid::SideCondition> lateral_side_names[] = {
    {"non_reflecting", fluid::SideCondition::non_reflecting},
    {"outflow", fluid::SideCondition::outflow}};
inline constexpr std::pair<const char*, fluid::InitialType> initial_type_names[] = {
    {"ambient", fluid::InitialType::ambient},
    {"incident_shock", fluid::InitialType::incident_shock},
    {"riemann", fluid::InitialType::riemann}};

inline constexpr std::pair<const char*, solid::BodyShape> body_shape_names[] = {
    {"cylinder", solid::BodyShape::cylinder}, {"gmsh", solid::BodyShape::gmsh}};
inline constexpr std::pair<const char*, solid::AxisymmetricElement> element_names[] = {
    {"tri3", solid::AxisymmetricElement::tri3}, {"quad4", solid::AxisymmetricElement::quad4}};
inline constexpr std::pair<const char*, solid::DamageModel> damage_model_names[] = {
    {"tuler_butcher", solid::DamageModel::tuler_butcher}, {"none", solid::DamageModel::none}};
inline constexpr std::pair<const char*, solid::StrengthDistribution> strength_distribution_names[] =
    {{"weibull", solid::StrengthDistribution::weibull},
     {"uniform", solid::StrengthDistribution::uniform}};
inline constexpr std::pair<const char*, solid::Regularization> regularization_names[] = {
    {"local", solid::Regularization::local}, {"nonlocal", solid::Regularization::nonlocal}};
inline constexpr std::pair<const char*, LoadType> load_type_names[] = {
    {"none", LoadType::none}, {"surface_pressure", LoadType::surface_pressure}};

inline constexpr std::pair<const char*, coupling::InterfaceOrder> interface_order_names[] = {
    {"first_order", coupling::InterfaceOrder::first},
    {"second_order", coupling::InterfaceOrder::second}};

} // namespace shockfrac::io::detail
