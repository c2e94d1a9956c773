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

class ScenarioDocument;

/// One paragraph on conjugate points, the caustic and the cut locus that holds for any scenario,
/// then one on the open scenario of `doc`: its field, how many extremals join A to B and of which
/// class, and whether its wind can focus the fan from A at all (calm, uniform and the linear shear
/// cannot). For the help, in the current language.
QString theoryExplanation(const ScenarioDocument& doc);

} // namespace zermelo::model
