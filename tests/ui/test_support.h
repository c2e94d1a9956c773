// Shared set-up of the GUI tests: the model's isolated settings, and a main window on the default
// scenario.
#pragma once

#include "control_panel.h"
#include "main_window.h"
#include "plane_view.h"
#include "../model/test_support.h"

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

} // namespace zermelo::ui::test
