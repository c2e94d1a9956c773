#include "experiments.h"

#include <QCoreApplication>

namespace zermelo::ui {

namespace {

/// The translation context of the experiment names.
struct ExperimentText {
    Q_DECLARE_TR_FUNCTIONS(zermelo::ui::Experiments)
};

ScenarioState shear(double h, std::vector<Vec2> starts)
{
    ScenarioState s;
    s.fieldName = "linear-shear";
    s.parameters = {{"h", h}};
    s.airspeed = 10.0;
    s.target = Vec2(0.0, 0.0);
    s.start = starts.front();
    s.extraStarts.assign(starts.begin() + 1, starts.end());
    s.view = Box{-2.6, 2.6, -2.6, 2.6};
    s.overlays.baselines = false;
    s.overlays.otherExtremals = false;
    return s;
}

std::vector<Experiment> build()
{
    std::vector<Experiment> out;
    const std::vector<Vec2> xAxis{{2.0, 0.0}, {1.0, 0.0}, {0.5, 0.0}, {-0.5, 0.0}, {-1.0, 0.0}, {-2.0, 0.0}};
    const std::vector<Vec2> yAxis{{0.0, 2.0}, {0.0, 1.0}, {0.0, 0.5}, {0.0, -0.5}, {0.0, -1.0}, {0.0, -2.0}};
    const std::vector<Vec2> quadrants{{1.5, 1.0}, {-1.5, 1.0}, {-1.5, -1.0}, {1.5, -1.0},
                                      {0.7, 0.5}, {-0.7, 0.5}, {-0.7, -0.5}, {0.7, -0.5}};
    for (double h : {1.0, 10.0, 0.1}) {
        const QString hs = QString::number(h);
        const QString group = ExperimentText::tr("Linear shear, V = 10 km/h, h = %1 km").arg(hs);
        const struct {
            const char* key;
            QString title;
            const std::vector<Vec2>& starts;
        } sets[] = {{"x-axis", ExperimentText::tr("Starts on the x axis"), xAxis},
                    {"y-axis", ExperimentText::tr("Starts on the y axis"), yAxis},
                    {"quadrants", ExperimentText::tr("Starts in the four quadrants"), quadrants}};
        for (const auto& set : sets) {
            Experiment e;
            e.id = QStringLiteral("shear-h%1-%2").arg(hs, QString::fromLatin1(set.key));
            e.title = set.title;
            e.group = group;
            e.state = shear(h, set.starts);
            e.state.title = ExperimentText::tr("h = %1 km: %2").arg(hs, set.title.toLower());
            out.push_back(e);
        }
    }
    {
        Experiment e;
        e.id = QStringLiteral("uniform-unreachable");
        e.title = ExperimentText::tr("Uniform wind faster than the airship (unreachable cone)");
        e.group = ExperimentText::tr("More");
        e.state.fieldName = "uniform";
        e.state.parameters = {{"u0", 15.0}, {"v0", 0.0}};
        e.state.airspeed = 10.0;
        e.state.start = Vec2(-1.5, 0.8);
        e.state.extraStarts = {{-1.5, -0.8}, {1.5, 1.0}, {1.5, -1.0}, {0.5, 2.0}, {0.5, -2.0}};
        e.state.overlays.timeToGo = true;
        e.state.title = e.title;
        out.push_back(e);
    }
    {
        Experiment e;
        e.id = QStringLiteral("vortex");
        e.title = ExperimentText::tr("Smooth vortex");
        e.group = ExperimentText::tr("More");
        e.state.fieldName = "vortex";
        e.state.parameters = {{"k", 20.0}, {"r0", 1.0}, {"cx", 0.5}, {"cy", 0.5}};
        e.state.start = Vec2(1.8, 1.2);
        e.state.overlays.backwardFamily = true;
        e.state.title = e.title;
        out.push_back(e);
    }
    {
        Experiment e;
        e.id = QStringLiteral("jet");
        e.title = ExperimentText::tr("Sinusoidal jet");
        e.group = ExperimentText::tr("More");
        e.state.fieldName = "jet";
        e.state.parameters = {{"U", 8.0}, {"L", 1.0}};
        e.state.start = Vec2(-2.0, 1.2);
        e.state.overlays.wavefronts = true;
        e.state.title = e.title;
        out.push_back(e);
    }
    return out;
}

} // namespace

std::vector<Experiment> experiments() { return build(); }

} // namespace zermelo::ui
