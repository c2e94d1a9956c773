// Shared set-up of the GUI tests: the model's isolated settings, and a main window on the default
// scenario.
#pragma once

#include "control_panel.h"
#include "main_window.h"
#include "plane_view.h"
#include "../model/test_support.h"
#include "scenario_state.h"

#include "zermelo/base/types.hpp"

#include <QSize>

#include <catch2/catch.hpp>

namespace zermelo::ui::test {

using model::test::IsolatedSettings;

/// The main window, shown at `size` with settings of its own on the default scenario and laid
/// out, so that pixel positions are current.
struct WindowFixture {
    IsolatedSettings settings;
    MainWindow window;
    explicit WindowFixture(const QSize& size = QSize(1280, 800))
    {
        window.resize(size);
        window.show();
        window.resetToDefaultScenario();
        window.planeView()->replot();
    }
    model::ScenarioDocument& doc() { return *window.document(); }
    PlaneView& view() { return *window.planeView(); }
    ControlPanel& panel() { return *window.controlPanel(); }
};

/// The double gyre (A = 1, ε = 0.25, ω = 0.2π, L = 1: period 10 h) with A and B inside its two
/// gyres, V = 4, leaving at `depart` (h): the tests' wind that changes with time.
inline model::ScenarioState doubleGyreState(double depart)
{
    model::ScenarioState s = model::ScenarioState::defaults();
    s.fieldName = "double-gyre";
    s.parameters = {{"A", 1.0}, {"eps", 0.25}, {"omega", 0.2 * kPi}, {"L", 1.0}};
    s.airspeed = 4.0;
    s.depart = depart;
    s.start = Vec2(0.3, 0.5);
    s.target = Vec2(1.7, 0.5);
    s.view = Box{-0.2, 2.2, -0.5, 1.5};
    return s;
}

} // namespace zermelo::ui::test
