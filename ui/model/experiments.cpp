#include "experiments.h"

#include "core_text.h"
#include "scenario_document.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <cmath>

namespace zermelo::model {

namespace {

/// The translation context of the experiment names.
struct ExperimentText {
    Q_DECLARE_TR_FUNCTIONS(zermelo::model::Experiments)
};

/// The seed's view, widened where the optimal paths from the starts leave it (h = 0.1 km: they
/// swing far along x), with a margin of 5 % and rounded out to 0.1 km.
Box framedView(const ScenarioState& s, const Box& seed)
{
    std::vector<Vec2> points{s.target};
    const WindFieldPtr field = buildField(s);
    std::vector<Vec2> starts{s.start};
    starts.insert(starts.end(), s.extraStarts.begin(), s.extraStarts.end());
    for (const Vec2& a : starts) {
        points.push_back(a);
        const Solution solution = solveSafely(coreScenario(s, field, a), nullptr);
        if (const Extremal* best = solution.best())
            for (const PathSample& p : best->path)
                points.push_back(p.position());
    }
    const Box paths = framingBox(points, 0.05);
    return Box{std::min(seed.xMin, std::floor(paths.xMin * 10.0) / 10.0), std::max(seed.xMax, std::ceil(paths.xMax * 10.0) / 10.0),
               std::min(seed.yMin, std::floor(paths.yMin * 10.0) / 10.0), std::max(seed.yMax, std::ceil(paths.yMax * 10.0) / 10.0)};
}

ScenarioState shear(double h, std::vector<Vec2> starts)
{
    ScenarioState s;
    s.fieldName = "linear-shear";
    s.parameters = {{"h", h}};
    s.airspeed = 10.0;
    s.target = Vec2(0.0, 0.0);
    s.start = starts.front();
    s.extraStarts.assign(starts.begin() + 1, starts.end());
    s.overlays.baselines = false;
    s.overlays.otherExtremals = false;
    s.view = framedView(s, Box{-2.6, 2.6, -2.6, 2.6});
    return s;
}

/// The seed's experiments: h = 1, 10, 0.1 km; starts on the x axis, on the y axis, in the quadrants.
std::vector<Experiment> seedExperiments()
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
            QString description;
            const std::vector<Vec2>& starts;
        } sets[] = {{"x-axis", ExperimentText::tr("Starts on the x axis"),
                     ExperimentText::tr("The seed's linear shear u = -(V/h)·y with h = %1 km: six starts on "
                                        "the x axis, where the wind is calm").arg(hs),
                     xAxis},
                    {"y-axis", ExperimentText::tr("Starts on the y axis"),
                     ExperimentText::tr("The seed's linear shear with h = %1 km: six starts on the y axis, "
                                        "across the shear").arg(hs),
                     yAxis},
                    {"quadrants", ExperimentText::tr("Starts in the four quadrants"),
                     ExperimentText::tr("The seed's linear shear with h = %1 km: eight starts in the four "
                                        "quadrants").arg(hs),
                     quadrants}};
        for (const auto& set : sets) {
            Experiment e;
            e.id = QStringLiteral("shear-h%1-%2").arg(hs, QString::fromLatin1(set.key));
            e.name = QStringLiteral("seed-h%1-%2").arg(hs, QString::fromLatin1(set.key));
            e.title = set.title;
            e.description = set.description;
            e.group = group;
            e.state = shear(h, set.starts);
            e.state.title = ExperimentText::tr("h = %1 km: %2").arg(hs, set.title.toLower());
            e.state.description = e.description;
            out.push_back(e);
        }
    }
    return out;
}

Experiment uniformCone()
{
    Experiment e;
    e.id = QStringLiteral("uniform-unreachable");
    e.name = e.id;
    e.title = ExperimentText::tr("Uniform wind faster than the airship (unreachable cone)");
    e.description = ExperimentText::tr("A uniform 15 km/h wind against V = 10 km/h: only starts inside the "
                                       "upwind cone can reach B, as the time-to-go map shows");
    e.group = ExperimentText::tr("More");
    e.state.fieldName = "uniform";
    e.state.parameters = {{"u0", 15.0}, {"v0", 0.0}};
    e.state.airspeed = 10.0;
    e.state.start = Vec2(-1.5, 0.8);
    e.state.extraStarts = {{-1.5, -0.8}, {1.5, 1.0}, {1.5, -1.0}, {0.5, 2.0}, {0.5, -2.0}};
    e.state.overlays.timeToGo = true;
    e.state.title = e.title;
    e.state.description = e.description;
    return e;
}

Experiment vortex()
{
    Experiment e;
    e.id = QStringLiteral("vortex");
    e.name = e.id;
    e.title = ExperimentText::tr("Smooth vortex");
    e.description = ExperimentText::tr("A smooth vortex beside B: the extremals into B curl around its core");
    e.group = ExperimentText::tr("More");
    e.state.fieldName = "vortex";
    e.state.parameters = {{"k", 20.0}, {"r0", 1.0}, {"cx", 0.5}, {"cy", 0.5}};
    e.state.start = Vec2(1.8, 1.2);
    e.state.overlays.backwardFamily = true;
    e.state.title = e.title;
    e.state.description = e.description;
    return e;
}

Experiment jet()
{
    Experiment e;
    e.id = QStringLiteral("jet");
    e.name = e.id;
    e.title = ExperimentText::tr("Sinusoidal jet");
    e.description = ExperimentText::tr("A sinusoidal jet u = U·sin(π·y/L): the wavefronts stretch along "
                                       "the fast lanes");
    e.group = ExperimentText::tr("More");
    e.state.fieldName = "jet";
    e.state.parameters = {{"U", 8.0}, {"L", 1.0}};
    e.state.start = Vec2(-2.0, 1.2);
    e.state.overlays.wavefronts = true;
    e.state.title = e.title;
    e.state.description = e.description;
    return e;
}

/// The vortex of vortex(), with the fan from A, its wavefronts, its caustic and its cut locus.
Experiment vortexTheory()
{
    Experiment e;
    e.id = QStringLiteral("vortex-caustic");
    e.name = e.id;
    e.title = ExperimentText::tr("Why seven extremals? The caustic and the cut locus");
    e.description = ExperimentText::tr("The smooth vortex: seven extremals join A to B; the caustic and the cut "
                                       "locus of the fan from A show why only one is the fastest (Help explains)");
    e.group = ExperimentText::tr("More");
    e.state = vortex().state;
    e.state.overlays.backwardFamily = false;
    e.state.overlays.forwardFan = true;
    e.state.overlays.wavefronts = true;
    e.state.overlays.caustic = true;
    e.state.overlays.cutLocus = true;
    e.state.title = e.title;
    e.state.description = e.description;
    return e;
}

/// The double gyre (its swing's period 10 h) between A below the gyres' dividing line and B above
/// it, both on it: the wind runs down the line, faster than the airship, so the optimum goes round
/// through one gyre or the other, up its outer side. As the line swings, the two routes trade
/// places: leaving at 4:40 the route through the left gyre is the faster (by about 4 %), leaving at
/// 4:50 the one through the right gyre (by about 5 %), as the command line finds:
///   zermelo-navigator --solve --field double-gyre --speed 2 --from 1,0.1 --to 1,0.9 --depart 4.6667
Experiment doubleGyreLater()
{
    Experiment e;
    e.id = QStringLiteral("double-gyre-later");
    e.name = e.id;
    e.title = ExperimentText::tr("The double gyre: ten minutes later, another route");
    e.description = ExperimentText::tr("A wind that changes with time: leaving A at 4:40 the fastest way up to B goes "
                                       "round through the left gyre; set the departure to 4:50 and it goes through "
                                       "the right one");
    e.group = ExperimentText::tr("More");
    e.state.fieldName = "double-gyre";
    e.state.parameters = {{"A", 1.0}, {"eps", 0.25}, {"omega", 0.2 * kPi}, {"L", 1.0}};
    e.state.airspeed = 2.0;
    e.state.depart = 4.0 + 40.0 / 60.0;
    e.state.start = Vec2(1.0, 0.1);
    e.state.target = Vec2(1.0, 0.9);
    e.state.overlays.baselines = false; // flown for steady winds only
    e.state.overlays.otherExtremals = false; // a dozen slow loops round the gyres would hide the two routes
    e.state.overlays.fastRegion = false; // most of the gyres are faster than the airship: the arrows say enough
    e.state.view = Box{-0.1, 2.1, -0.3, 1.3};
    e.state.title = e.title;
    e.state.description = e.description;
    return e;
}

/// The bundled wind file's sea breeze (resources/winds/sea-breeze.csv, scripts/make-sea-breeze.py):
/// a coast along x = 0 with the sea to the west, a light south-westerly, and in the afternoon an
/// onshore breeze of up to 6 m/s more within about 12 km of the coast. Flying from the land back
/// out to sea at 14:00 the airship meets the breeze head on: the optimum takes 1.599 h where calm
/// air would take 0.849 h, its ground speed down to about 16 km/h at the coast, as
///   zermelo-navigator --scenario sea-breeze --solve
/// finds.
Experiment seaBreeze()
{
    Experiment e;
    e.id = QStringLiteral("sea-breeze");
    e.name = e.id;
    e.title = ExperimentText::tr("Sea breeze: a wind from a data file");
    e.description = ExperimentText::tr("A wind read from a data file: in the afternoon the sea breeze blows onshore "
                                       "across the coast at x = 0, and flying back out to sea against it takes almost "
                                       "twice as long as in calm air");
    e.group = ExperimentText::tr("More");
    e.state.fieldName = kWindFileFieldName;
    e.state.parameters.clear();
    e.state.windFile = QStringLiteral(":/winds/sea-breeze.csv");
    e.state.airspeed = 40.0;
    e.state.depart = 14.0;
    e.state.start = Vec2(12.0, -12.0);
    e.state.target = Vec2(-12.0, 12.0);
    e.state.overlays.baselines = false;      // flown for steady winds only
    e.state.overlays.otherExtremals = false;
    e.state.overlays.fastRegion = false;     // the breeze is slower than the airship everywhere
    e.state.view = Box{-21.0, 21.0, -23.5, 23.5};
    e.state.title = e.title;
    e.state.description = e.description;
    return e;
}

std::vector<Experiment> build()
{
    std::vector<Experiment> out = seedExperiments();
    for (Experiment e : {uniformCone(), vortex(), vortexTheory(), jet(), doubleGyreLater(), seaBreeze()})
        out.push_back(std::move(e));
    return out;
}

} // namespace

std::vector<Experiment> experiments() { return build(); }

namespace {

/// What the open scenario shows of it: its field, and its extremals through A and B by class.
QString openScenarioText(const ScenarioDocument& doc)
{
    const ScenarioState& st = doc.state();
    const FieldPreset* preset = findPreset(st.fieldName);
    const QString field = preset ? presetTitle(*preset)
        : st.isWindFile()        ? ExperimentText::tr("the wind from %1").arg(QFileInfo(st.windFile).fileName())
                                 : ExperimentText::tr("the custom wind");
    if (doc.solving())
        return ExperimentText::tr("The open scenario (%1) is still being solved.").arg(field);
    const Solution& s = doc.solution();
    if (!s)
        return ExperimentText::tr("In the open scenario (%1) no extremal joins A to B, so there is nothing to compare.").arg(field);
    int global = 0, local = 0, notLocal = 0;
    for (const Extremal& e : s.candidates) {
        global += e.kind == ExtremalClass::GloballyOptimal ? 1 : 0;
        local += e.kind == ExtremalClass::LocallyOptimal ? 1 : 0;
        notLocal += e.kind == ExtremalClass::NotLocallyOptimal ? 1 : 0;
    }
    const bool focusFree = st.fieldName == "calm" || st.fieldName == "uniform" || st.fieldName == "linear-shear";
    QString text;
    if (s.candidates.size() == 1)
        text = ExperimentText::tr("In the open scenario (%1) one extremal joins A to B, and it is the fastest.").arg(field);
    else
        text = ExperimentText::tr("In the open scenario (%1) %2 extremals join A to B: globally optimal %3, locally "
                                  "optimal %4, not locally optimal %5.")
                   .arg(field)
                   .arg(s.candidates.size())
                   .arg(global)
                   .arg(local)
                   .arg(notLocal);
    if (focusFree)
        text += QLatin1Char(' ')
            + ExperimentText::tr("In this wind the fan from A never focuses: there are no conjugate points and no "
                                 "caustic, so every extremal through A and B is at least locally optimal.");
    else if (s.candidates.size() == 1)
        text += QLatin1Char(' ')
            + ExperimentText::tr("Turn on the caustic and the cut locus and drag A: where B falls beyond them, more "
                                 "extremals appear.");
    return text;
}

} // namespace

QString theoryExplanation(const ScenarioDocument& doc)
{
    return ExperimentText::tr(
        "Why several extremals, and why only one wins. Every extremal obeys Zermelo's equation, so each is a "
        "candidate; but an extremal is only optimal until two things can happen to it. First, its neighbours in "
        "the fan from A may cross it: where the fan focuses (a conjugate point, marked × on the other "
        "extremals), a slightly different heading reaches the same point in the same time, and past it the "
        "extremal is not even locally optimal. The conjugate points of the whole fan form the caustic; the "
        "wavefronts fold into swallowtails with their cusps on it. Second, an extremal that is still locally "
        "optimal may be beaten by a quite different one: the cut locus is where two optimal extremals from A "
        "arrive at the same time, and past it an extremal is no longer the fastest. Where B lies beyond the "
        "caustic or the cut locus, several extremals join A to B and all but one lose. Drag A and watch the "
        "extremals change their class as the caustic and the cut locus sweep past B.")
        + QStringLiteral("\n\n") + openScenarioText(doc);
}

} // namespace zermelo::model
