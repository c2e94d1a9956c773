/// The seed paper's experiments (V = 10 km/h; h = 1, 10, 0.1 km; starts on the x axis, on the
/// y axis, in the four quadrants) and a few further showcases, as ready scenarios.
#pragma once

#include "scenario_state.h"

#include <QString>

#include <vector>

namespace zermelo::model {

struct Experiment {
    QString id;          ///< stable, e.g. "shear-h1-x-axis"
    QString name;        ///< its file in the bundled library, e.g. "seed-h1-x-axis" (:/scenarios/NAME.json)
    QString title;       ///< menu text
    QString group;       ///< submenu
    QString description; ///< one line, the menu's tooltip and the file's "description"
    ScenarioState state; ///< state.description == description
};

/// In menu order, with the titles in the current language (built anew on each call, so that a
/// change of language shows).
std::vector<Experiment> experiments();

/// One paragraph on conjugate points, the caustic and the cut locus, for the help and the
/// vortex-caustic experiment, in the current language.
QString theoryExplanation();

} // namespace zermelo::model
