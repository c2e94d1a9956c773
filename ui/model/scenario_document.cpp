#include "scenario_document.h"

#include "core_text.h"
#include "wind_files.h"

#include <QScopeGuard>

#include <zermelo/closed_form/closed_form.hpp>
#include <zermelo/fields/expression_field.hpp>
#include <zermelo/search/solver.hpp>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QThread>
#include <QUndoCommand>

#include <algorithm>
#include <cmath>
#include <exception>

namespace zermelo::model {

namespace {

/// Replaces the document's state; consecutive commands of the same kind carrying the same
/// non-zero interaction token merge, so a whole drag is one undo step.
class StateCommand final : public QUndoCommand {
public:
    StateCommand(ScenarioDocument* doc, ScenarioState before, ScenarioState after, const QString& text,
                 ScenarioDocument::EditKind kind, quint64 token, bool affectsView)
        : QUndoCommand(text)
        , m_doc(doc)
        , m_before(std::move(before))
        , m_after(std::move(after))
        , m_kind(kind)
        , m_token(token)
        , m_affectsView(affectsView)
    {
    }

    void undo() override { m_doc->applyState(m_before, m_affectsView); }
    void redo() override { m_doc->applyState(m_after, m_affectsView); }
    int id() const override { return m_token != 0 ? static_cast<int>(m_kind) : -1; }

    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* o = dynamic_cast<const StateCommand*>(other);
        if (!o || o->m_token != m_token || o->m_kind != m_kind || o->m_affectsView != m_affectsView)
            return false;
        m_after = o->m_after;
        return true;
    }

private:
    ScenarioDocument* m_doc;
    ScenarioState m_before, m_after;
    ScenarioDocument::EditKind m_kind;
    quint64 m_token;
    bool m_affectsView;
};

bool sameBox(const Box& a, const Box& b)
{
    return a.xMin == b.xMin && a.xMax == b.xMax && a.yMin == b.yMin && a.yMax == b.yMax;
}

double diagonal(const Box& b) { return std::hypot(b.width(), b.height()); }

/// The box a view's grid of about `cells` a side covers, its cells square-ish.
GridSpec viewGrid(const Box& view, int cells)
{
    GridSpec grid;
    grid.box = view;
    const double aspect = grid.box.height() / grid.box.width();
    grid.nx = aspect <= 1.0 ? cells : std::max(8, static_cast<int>(cells / aspect));
    grid.ny = aspect <= 1.0 ? std::max(8, static_cast<int>(cells * aspect)) : cells;
    return grid;
}

Solution failure(SolveStatus status, Diagnostic why)
{
    Solution s;
    s.status = status;
    s.message = describe(why);
    s.diagnostic = std::move(why);
    return s;
}

/// The diagnostic of an exception from the core: its own, or Unexpected with its what().
Diagnostic diagnosticOf(const std::exception& e)
{
    if (const auto* d = dynamic_cast<const DiagnosticError*>(&e))
        return d->diagnostic();
    return Diagnostic(DiagnosticCode::Unexpected, {std::string(e.what())});
}

} // namespace

Solution solveSafely(const Scenario& scenario, const std::atomic<bool>* cancel, const SearchBudget& budget)
{
    try {
        SolverOptions options;
        options.cancel = cancel;
        options.budget = budget;
        return solve(scenario, options);
    } catch (const std::exception& e) {
        return failure(SolveStatus::InvalidInput, diagnosticOf(e));
    }
}

ScenarioDocument::ScenarioDocument(QObject* parent)
    : QObject(parent)
    , m_solveJob(this, [this](SolveResults&& r) { acceptSolutions(std::move(r.main), std::move(r.extras)); })
    , m_flightJob(this,
                  [this](FlightResults&& r) {
                      m_flights = std::move(r);
                      m_flightsCurrent = true;
                      ++m_revisions.flights;
                      emit overlaysChanged();
                      updateBusy();
                  })
    , m_backwardJob(this,
                    [this](BackwardResults&& b) {
                        m_backward = std::move(b);
                        ++m_revisions.backward;
                        emit overlaysChanged();
                        updateBusy();
                    })
    , m_mapJob(this, [this](MapResults&& m) {
        m_map = std::move(m);
        ++m_revisions.map;
        emit overlaysChanged();
        updateBusy();
    })
    , m_theoryJob(this,
                  [this](TheoryResults&& t) {
                      m_theory = std::move(t);
                      ++m_revisions.theory;
                      emit overlaysChanged();
                      updateBusy();
                  })
    , m_corridorJob(this, [this](CorridorResults&& c) {
        m_corridor = std::move(c);
        ++m_revisions.corridor;
        emit overlaysChanged();
        updateBusy();
    })
{
    m_undo.setUndoLimit(500);
    m_state.fieldName.clear(); // forces the first applyState to build everything
    applyState(ScenarioState::defaults(), true);
}

ScenarioDocument::~ScenarioDocument()
{
    m_solveJob.cancelAndWait();
    m_flightJob.cancelAndWait();
    m_backwardJob.cancelAndWait();
    m_mapJob.cancelAndWait();
    m_theoryJob.cancelAndWait();
    m_corridorJob.cancelAndWait();
}

bool ScenarioDocument::busy() const
{
    return m_solveJob.busy() || m_flightJob.busy() || m_backwardJob.busy() || m_mapJob.busy() || m_theoryJob.busy()
        || m_corridorJob.busy();
}

bool ScenarioDocument::waitForIdle(int timeoutMs)
{
    QElapsedTimer timer;
    timer.start();
    while (busy()) {
        if (timer.elapsed() > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        if (busy())
            QThread::msleep(1);
    }
    QCoreApplication::processEvents();
    return true;
}

void ScenarioDocument::updateBusy()
{
    const bool b = busy();
    if (b != m_lastBusy) {
        m_lastBusy = b;
        emit busyChanged(b);
    }
}

void ScenarioDocument::beginInteraction()
{
    const bool was = interacting();
    m_token = ++m_tokenCounter;
    if (!was)
        emit interactionChanged(true);
}

void ScenarioDocument::endInteraction()
{
    const bool was = interacting();
    m_token = 0;
    if (m_flightsCoarse && !m_solving)
        startFlights(); // refine what was computed coarsely during the drag
    if (m_mapCoarse)
        startMap();
    if (m_theoryCoarse)
        startTheory();
    if (m_corridorCoarse)
        startCorridor();
    if (was)
        emit interactionChanged(false);
}

void ScenarioDocument::push(ScenarioState next, const QString& text, EditKind kind, bool affectsView)
{
    if (!affectsView)
        next.view = m_state.view;
    // A view that answers an applied state (an undo, a redo, the first application of an edit)
    // with an edit of its own, e.g. a control rounding the value it shows, would push a command
    // from inside the stack's undo or redo and cut off the steps still to redo: it edits nothing.
    if (next == m_state || m_applying > 0)
        return;
    m_undo.push(new StateCommand(this, m_state, std::move(next), text, kind, m_token, affectsView));
}

void ScenarioDocument::setStart(const Vec2& p)
{
    ScenarioState n = m_state;
    n.start = p;
    push(std::move(n), tr("Move A"), EditKind::Start);
}

void ScenarioDocument::setTarget(const Vec2& p)
{
    ScenarioState n = m_state;
    n.target = p;
    push(std::move(n), tr("Move B"), EditKind::Target);
}

void ScenarioDocument::setAirspeed(double v)
{
    ScenarioState n = m_state;
    n.airspeed = v;
    push(std::move(n), tr("Change airspeed"), EditKind::Airspeed);
}

void ScenarioDocument::setDepart(double t0)
{
    if (!std::isfinite(t0) || std::abs(t0) > kMaxDepart)
        return;
    ScenarioState n = m_state;
    n.depart = t0;
    push(std::move(n), tr("Change departure"), EditKind::Depart);
}

void ScenarioDocument::setFieldName(const std::string& name)
{
    const FieldPreset* preset = findPreset(name);
    if (!preset || name == m_state.fieldName)
        return;
    ScenarioState n = m_state;
    n.fieldName = name;
    n.parameters.clear();
    for (const ParameterSpec& p : preset->parameters)
        n.parameters[p.key] = p.defaultValue;
    push(std::move(n), tr("Change wind field"), EditKind::Field);
}

void ScenarioDocument::setParameter(const std::string& key, double value)
{
    ScenarioState n = m_state;
    n.parameters[key] = value;
    push(std::move(n), tr("Change %1").arg(QString::fromStdString(key)), EditKind::Parameter);
}

bool ScenarioDocument::setExpressions(const std::string& u, const std::string& v, const ParameterMap& parameters)
{
    if (!ExpressionField::create(u, v, parameters))
        return false;
    ScenarioState n = m_state;
    n.fieldName = kExpressionFieldName;
    n.uExpression = u;
    n.vExpression = v;
    n.parameters = parameters;
    push(std::move(n), m_state.isExpression() ? tr("Edit custom wind") : tr("Custom wind"), EditKind::Expression);
    return true;
}

WindFileOpened ScenarioDocument::openWindFile(const QString& path)
{
    WindFileOpened out;
    const bool resource = path.startsWith(QLatin1String(":/"));
    const QString absolute = resource ? path : QFileInfo(path).absoluteFilePath();
    std::shared_ptr<const GriddedWindField> wind;
    try {
        wind = loadWindField(absolute);
    } catch (const std::exception& e) {
        out.error = diagnosticText(diagnosticOf(e));
        return out;
    }
    ScenarioState n = m_state;
    n.fieldName = kWindFileFieldName;
    n.parameters.clear();
    n.windFile = absolute;
    const Box extent = wind->extent();
    if (!extent.contains(n.start) || !extent.contains(n.target)) {
        const double middle = 0.5 * (extent.yMin + extent.yMax);
        n.start = Vec2(extent.xMin + 0.25 * extent.width(), middle);
        n.target = Vec2(extent.xMin + 0.75 * extent.width(), middle);
        out.movedPoints = true;
    }
    std::erase_if(n.extraStarts, [&extent](const Vec2& p) { return !extent.contains(p); });
    if (!wind->stationary() && (n.depart < wind->firstTime() || n.depart >= wind->lastTime())) {
        n.depart = wind->firstTime();
        out.movedDepart = true;
    }
    n.view = framingBox({Vec2(extent.xMin, extent.yMin), Vec2(extent.xMax, extent.yMax)}, 0.04);
    if (const auto problem = validateState(n)) {
        out = {};
        out.error = problem->text();
        return out;
    }
    push(std::move(n), tr("Open wind file"), EditKind::Field, true);
    out.ok = true;
    return out;
}

void ScenarioDocument::setOverlays(const Overlays& overlays)
{
    ScenarioState n = m_state;
    n.overlays = overlays;
    push(std::move(n), tr("Change overlays"), EditKind::Overlays);
}

std::optional<Diagnostic> ScenarioDocument::setObstacles(const Obstacles& obstacles, const QString& undoText)
{
    if (auto refused = validateObstacles(obstacles))
        return refused;
    ScenarioState n = m_state;
    n.obstacles = obstacles;
    push(std::move(n), undoText, EditKind::Obstacles);
    return std::nullopt;
}

void ScenarioDocument::setWavefrontTimes(const std::vector<double>& times)
{
    ScenarioState n = m_state;
    n.wavefrontTimes = times;
    push(std::move(n), tr("Change wavefront times"), EditKind::Wavefronts);
}

void ScenarioDocument::loadState(const ScenarioState& state, const QString& undoText)
{
    push(state, undoText, EditKind::Whole, true);
}

void ScenarioDocument::setView(const Box& view)
{
    if (!view.valid() || sameBox(view, m_state.view))
        return;
    m_state.view = view;
    scanField();
    if (m_state.overlays.forwardFan || m_state.overlays.wavefronts)
        startFlights();
    startBackward();
    startMap();
}

void ScenarioDocument::applyState(const ScenarioState& next, bool affectsView)
{
    ++m_applying;
    const auto applied = qScopeGuard([this] { --m_applying; });
    ScenarioState s = next;
    if (!affectsView)
        s.view = m_state.view;
    const ScenarioState old = std::exchange(m_state, s);
    const bool first = old.fieldName.empty();

    const bool fieldChanged = first || old.fieldName != s.fieldName || old.parameters != s.parameters
        || old.airspeed != s.airspeed
        || (s.isExpression() && (old.uExpression != s.uExpression || old.vExpression != s.vExpression))
        || (s.isWindFile() && old.windFile != s.windFile);
    ++m_revisions.state;
    if (fieldChanged) {
        ++m_revisions.field;
        m_windFileReread = false;
        try {
            if (s.isWindFile()) // read again here when it changed on disk, so that the window can say so
                loadWindField(s.windFile, &m_windFileReread);
            m_field = buildField(s);
            m_fieldError = {};
        } catch (const std::exception& e) {
            m_field.reset();
            m_fieldError = diagnosticOf(e);
        }
    }
    const bool viewMoved = first || !sameBox(old.view, s.view);
    if (fieldChanged || viewMoved)
        scanField();
    // The no-fly zones change every path, family and map, as a move of B does.
    const bool targetMoved = first || old.target != s.target || old.obstacles != s.obstacles;
    const bool solveInputs = fieldChanged || targetMoved || old.start != s.start || old.extraStarts != s.extraStarts
        || old.depart != s.depart;
    const bool flightInputs = old.overlays.forwardFan != s.overlays.forwardFan
        || old.overlays.wavefronts != s.overlays.wavefronts || old.wavefrontTimes != s.wavefrontTimes;

    emit scenarioChanged();
    if (fieldChanged && m_windFileReread)
        emit windFileWasReread();
    if (viewMoved && affectsView)
        emit viewChanged();

    if (solveInputs)
        resolve();
    else if (flightInputs || (viewMoved && (s.overlays.forwardFan || s.overlays.wavefronts)))
        startFlights();
    // In a wind that changes with time the family into B arrives when the optimal path does (it is
    // started again with each solution, acceptSolutions), and the map is the time from A leaving at
    // the departure: both follow A and the departure too.
    if (fieldChanged || targetMoved || viewMoved || old.overlays.backwardFamily != s.overlays.backwardFamily)
        startBackward();
    if (fieldChanged || targetMoved || viewMoved || old.overlays.timeToGo != s.overlays.timeToGo)
        startMap();
    else if (timeVarying() && solveInputs && s.overlays.timeToGo) {
        // The map from A of a drag of A (or of the departure) is computed on release: redrawn
        // at every move its colours and isochrones cost the window more than a frame.
        if (interacting()) {
            m_mapJob.cancel();
            m_mapCoarse = true; // endInteraction starts it
        } else {
            startMap();
        }
    }
    if (solveInputs || viewMoved || old.overlays.caustic != s.overlays.caustic || old.overlays.cutLocus != s.overlays.cutLocus)
        startTheory();
    if (solveInputs || viewMoved || old.overlays.corridor != s.overlays.corridor)
        startCorridor();
    updateBusy();
}

void ScenarioDocument::scanField()
{
    Diagnostic warning;
    const auto* expression = dynamic_cast<const ExpressionField*>(m_field.get());
    if (expression && m_state.isExpression() && m_state.view.valid()) {
        // 97 samples a side (a ninety-sixth of the view apart) and the poles between them.
        if (auto where = scanExpressionField(*expression, m_state.view, 97))
            warning = std::move(*where);
    }
    if (warning != m_fieldWarning) {
        m_fieldWarning = warning;
        emit fieldWarningChanged();
    }
}

void ScenarioDocument::resolve()
{
    if (!m_field) {
        m_solveJob.cancel();
        acceptSolutions(failure(SolveStatus::InvalidInput, m_fieldError), {});
        return;
    }
    // With no-fly zones the closed forms of the free wind do not apply: the solve, whose search
    // goes round the zones, runs in the background as any other.
    if (m_state.obstacles.empty() && closedFormFor(*m_field, m_state.target) != ClosedForm::None) {
        m_solveJob.cancel();
        QElapsedTimer clock;
        clock.start();
        Solution main = solveSafely(coreScenario(m_state, m_field, m_state.start), nullptr);
        std::vector<StartSolution> extras;
        for (const Vec2& p : m_state.extraStarts)
            extras.push_back({p, solveSafely(coreScenario(m_state, m_field, p), nullptr)});
        m_solveNanoseconds += clock.nsecsElapsed();
        acceptSolutions(std::move(main), std::move(extras));
        return;
    }
    if (m_solution && m_solution.best())
        m_stalePath = m_solution.best()->path;
    m_solution = failure(SolveStatus::NotFound, {}); // solving(): the views say so
    m_extraSolutions.clear();
    m_solving = true;
    m_flightsCurrent = false;
    ++m_revisions.solution;
    emit solutionChanged();
    const ScenarioState state = m_state;
    const WindFieldPtr field = m_field;
    const SearchBudget budget = m_searchBudget;
    m_solveJob.start([state, field, budget](const std::atomic<bool>& cancel) {
        SolveResults r;
        r.main = solveSafely(coreScenario(state, field, state.start), &cancel, budget);
        for (const Vec2& p : state.extraStarts) {
            if (cancel.load())
                break;
            r.extras.push_back({p, solveSafely(coreScenario(state, field, p), &cancel, budget)});
        }
        return r;
    });
    updateBusy();
}

void ScenarioDocument::acceptSolutions(Solution main, std::vector<StartSolution> extras)
{
    m_solution = std::move(main);
    m_extraSolutions = std::move(extras);
    m_solving = false;
    m_stalePath.clear();
    ++m_revisions.solution;
    emit solutionChanged();
    startFlights();
    if (timeVarying())
        startBackward(); // arriving when the new optimal path does
    updateBusy();
}

Box ScenarioDocument::overlayBounds() const
{
    const Box& v = m_state.view;
    const double mx = m_tuning.boundsMargin * v.width(), my = m_tuning.boundsMargin * v.height();
    return Box{v.xMin - mx, v.xMax + mx, v.yMin - my, v.yMax + my};
}

const Diagnostic& ScenarioDocument::overlayError() const
{
    static const Diagnostic none;
    const Overlays& o = m_state.overlays;
    // Not computed in a wind that changes with time: the legend says so, it is no failure.
    const auto failed = [](const Diagnostic& d) { return d && d.code != DiagnosticCode::WindNotStationary; };
    if (o.timeToGo && failed(m_map.error))
        return m_map.error;
    if ((o.caustic || o.cutLocus) && failed(m_theory.error))
        return m_theory.error;
    if (o.corridor && failed(m_corridor.error))
        return m_corridor.error;
    if (o.backwardFamily && failed(m_backward.error))
        return m_backward.error;
    if ((o.forwardFan || o.wavefronts) && failed(m_flights.error))
        return m_flights.error;
    return none;
}

std::vector<double> ScenarioDocument::wavefrontTimesInUse() const
{
    if (!m_state.wavefrontTimes.empty())
        return m_state.wavefrontTimes;
    const double base = m_solution ? m_solution.travelTime
                                   : 0.5 * diagonal(m_state.view) / std::max(m_state.airspeed, 1e-9);
    if (!(base > 0.0) || !std::isfinite(base))
        return {};
    return {0.25 * base, 0.5 * base, 0.75 * base, base};
}

void ScenarioDocument::startFlights()
{
    m_flightsCurrent = false;
    if (!m_field || m_solving) {
        m_flightJob.cancel();
        if (!m_field) {
            m_flights = {};
            m_flightsCurrent = true;
            ++m_revisions.flights;
            emit overlaysChanged();
        }
        updateBusy();
        return;
    }
    // In a wind that changes with time the baselines and the fan leave A at scenario.depart, the
    // fronts are the isochrones of that departure (core/MATH.md § Fans and baselines in time).
    const Scenario scenario = coreScenario(m_state, m_field, m_state.start);
    const bool fan = m_state.overlays.forwardFan, fronts = m_state.overlays.wavefronts;
    const std::vector<double> times = fronts ? wavefrontTimesInUse() : std::vector<double>{};
    const Box bounds = overlayBounds();
    const double crossing = diagonal(m_state.view) / std::max(m_state.airspeed, 1e-9);
    double duration = m_solution ? m_tuning.fanPastArrival * m_solution.travelTime : crossing;
    if (!times.empty())
        duration = std::max(duration, *std::max_element(times.begin(), times.end()) * m_tuning.fanPastLastFront);
    duration = std::clamp(duration, 1e-6, m_tuning.fanMaxCrossings * crossing);
    const double maxGap = m_tuning.frontMaxGap * diagonal(m_state.view);
    // During a drag the fronts use fewer extremals, so the pool keeps up (refined on release), and
    // the overlays are computed on one thread, leaving the other cores to the window.
    m_flightsCoarse = interacting() && fronts;
    const int count = fronts ? (m_flightsCoarse ? m_tuning.frontMembersDragging : m_tuning.frontMembers) : m_tuning.fanMembers;
    const int samples = m_tuning.fanSamples;
    const int threads = interacting() ? 1 : 0;

    m_flightJob.start([scenario, fan, fronts, times, bounds, duration, maxGap, count, samples,
                       threads](const std::atomic<bool>& cancel) {
        FlightResults r;
        r.depart = scenario.depart;
        if (validateScenario(scenario))
            return r;
        try {
            r.pursuit = flyPursuit(scenario);
            if (cancel.load())
                return r;
            r.straightTrack = flyStraightTrack(scenario);
            if ((fan || fronts) && !cancel.load()) {
                FamilyOptions o;
                o.count = count;
                o.samples = samples;
                o.duration = duration;
                o.bounds = bounds;
                o.cancel = &cancel;
                o.threads = threads;
                r.fan = zermelo::forwardFan(scenario, o);
                if (fronts && !cancel.load()) {
                    std::vector<double> usable;
                    for (double t : times)
                        if (t <= r.fan.duration)
                            usable.push_back(t);
                    r.fronts = wavefronts(r.fan, usable, maxGap);
                }
                if (!fan) {
                    // Only the fronts were asked for: the members themselves are not drawn.
                    r.fan.members.clear();
                    r.fan.diffracted.clear();
                }
            }
        } catch (const std::exception& e) {
            // An overlay that cannot be computed is left empty and says why.
            r.error = diagnosticOf(e);
        }
        return r;
    });
    updateBusy();
}

template <class Job, class Results>
void ScenarioDocument::dropOverlay(Job& job, Results& results, bool shown, quint64& revision)
{
    job.cancel();
    if (shown) {
        results = {};
        ++revision;
        emit overlaysChanged();
    }
    updateBusy();
}

template <class Job, class Results>
bool ScenarioDocument::refuseTimeVarying(Job& job, Results& results, quint64& revision)
{
    if (!timeVarying())
        return false;
    job.cancel();
    Results refused;
    refused.error = *requireStationary(*m_field);
    if (!(results.error == refused.error)) {
        results = std::move(refused);
        ++revision;
        emit overlaysChanged();
    }
    updateBusy();
    return true;
}

void ScenarioDocument::startBackward()
{
    if (!m_state.overlays.backwardFamily || !m_field) {
        dropOverlay(m_backwardJob, m_backward, !m_backward.family.members.empty() || m_backward.error || m_backward.noArrival,
                    m_revisions.backward);
        return;
    }
    // In a wind that changes with time the family into B needs its arrival time
    // (core/MATH.md § Fans and baselines in time): the optimal path's, t0 + T. While it is being
    // solved the family waits for it (acceptSolutions starts it); without one there is none.
    std::optional<double> arrival;
    if (timeVarying()) {
        if (m_solving) {
            m_backwardJob.cancel();
            updateBusy();
            return;
        }
        if (!m_solution || !std::isfinite(m_solution.travelTime)) {
            m_backwardJob.cancel();
            if (!m_backward.noArrival) {
                m_backward = {};
                m_backward.noArrival = true;
                ++m_revisions.backward;
                emit overlaysChanged();
            }
            updateBusy();
            return;
        }
        arrival = m_state.depart + m_solution.travelTime;
    }
    const Scenario scenario = coreScenario(m_state, m_field, m_state.start);
    const Box bounds = overlayBounds();
    const double duration = m_tuning.backwardCrossings * diagonal(bounds) / std::max(m_state.airspeed, 1e-9);
    const int count = m_tuning.backwardMembers, samples = m_tuning.backwardSamples;
    m_backwardJob.start([scenario, bounds, duration, count, samples, arrival](const std::atomic<bool>& cancel) {
        FamilyOptions o;
        o.count = count;
        o.samples = samples;
        o.duration = duration;
        o.bounds = bounds;
        o.cancel = &cancel;
        o.arrival = arrival;
        BackwardResults r;
        r.arrival = arrival;
        try {
            r.family = zermelo::backwardFamily(scenario, o);
        } catch (const std::exception& e) {
            r.error = diagnosticOf(e);
        }
        return r;
    });
    updateBusy();
}

void ScenarioDocument::startMap()
{
    if (!m_state.overlays.timeToGo || !m_field) {
        dropOverlay(m_mapJob, m_map, m_map.map || m_map.error, m_revisions.map);
        return;
    }
    const Scenario scenario = coreScenario(m_state, m_field, m_state.start);
    // In a wind that changes with time the time to go to B depends on when the airship is at a
    // place: the map is the time from A leaving at the departure, T(A → x), from the fan from A
    // (core/MATH.md § Fans and baselines in time).
    const bool fromStart = timeVarying();
    const int levels = m_tuning.isochroneLevels;
    // During a drag a fan of half the rays and samples keeps up (refined on release, see endInteraction).
    m_mapCoarse = interacting();
    const int coarsening = m_mapCoarse ? m_tuning.mapCoarsening : 1;
    // Among no-fly zones the map is the grid's, which has no rays or samples to thin (timeToGoMap):
    // during a drag its grid has that many times fewer cells a side instead, so a quarter of the
    // cells its Dijkstra settles.
    const int cells = scenario.obstacles.empty() ? m_tuning.mapCells : std::max(8, m_tuning.mapCells / coarsening);
    const GridSpec grid = viewGrid(m_state.view, cells);
    ++(m_mapCoarse ? m_mapRequestsCoarse : m_mapRequestsFull);
    const std::shared_ptr<MapCounters> counters = m_mapCounters;
    const QThread* own = thread();
    m_mapJob.start([scenario, grid, levels, coarsening, fromStart, counters, own](const std::atomic<bool>& cancel) {
        ++(coarsening > 1 ? counters->coarse : counters->full);
        if (QThread::currentThread() == own)
            ++counters->onOwnThread;
        MapResults r;
        r.fromStart = fromStart;
        r.depart = scenario.depart;
        try {
            // The value function from the fan into B (or from A), second order, right past its
            // caustics (the grid solver's first-order map stays the independent check of the tests).
            MapOptions o;
            o.cancel = &cancel;
            o.direction = fromStart ? MapDirection::FromStart : MapDirection::ToTarget;
            o.headings /= coarsening;
            o.samples /= coarsening;
            TimeToGoMap map = zermelo::timeToGoMap(scenario, grid, o);
            r.isochrones = isochrones(map, levels, &cancel);
            r.map = std::move(map);
        } catch (const std::exception& e) {
            r.error = diagnosticOf(e); // shown by the view
        }
        return r;
    });
    updateBusy();
}

ScenarioDocument::MapWork ScenarioDocument::mapWork() const
{
    MapWork w;
    w.requestedFull = m_mapRequestsFull;
    w.requestedCoarse = m_mapRequestsCoarse;
    w.computedFull = m_mapCounters->full.load();
    w.computedCoarse = m_mapCounters->coarse.load();
    w.computedOnOwnThread = m_mapCounters->onOwnThread.load();
    return w;
}

void ScenarioDocument::startTheory()
{
    const Overlays& o = m_state.overlays;
    if (!(o.caustic || o.cutLocus) || !m_field) {
        dropOverlay(m_theoryJob, m_theory, m_theory.caustic || m_theory.cutLocus || m_theory.error, m_revisions.theory);
        return;
    }
    // In a wind that changes with time the fan leaves A at the departure (JacobiFanOptions; its
    // conjugate points at their own clock times: core/MATH.md § Fans and baselines in time).
    const Scenario scenario = coreScenario(m_state, m_field, m_state.start);
    const Box bounds = overlayBounds();
    // The fan spans the time to cross the view twice: its caustic and cut locus over the whole view.
    const double duration = std::clamp(m_tuning.theoryCrossings * diagonal(m_state.view) / std::max(m_state.airspeed, 1e-9),
                                       1e-6, m_tuning.theoryMaxHours);
    // During a drag a coarser fan keeps up (refined on release, see endInteraction).
    m_theoryCoarse = interacting();
    const int rays = m_theoryCoarse ? m_tuning.theoryRaysDragging : m_tuning.theoryRays;
    const int samples = m_tuning.theorySamples;
    const bool wantCaustic = o.caustic, wantCut = o.cutLocus;
    m_theoryJob.start([scenario, bounds, duration, rays, samples, wantCaustic, wantCut](const std::atomic<bool>& cancel) {
        TheoryResults r;
        r.depart = scenario.depart;
        if (validateScenario(scenario))
            return r;
        try {
            JacobiFanOptions fo;
            fo.count = rays;
            fo.samples = samples;
            fo.duration = duration;
            fo.bounds = bounds;
            fo.cancel = &cancel;
            const JacobiFan fan = forwardJacobiFan(scenario, fo);
            if (!fan.complete || cancel.load())
                return r;
            if (wantCaustic)
                r.caustic = zermelo::caustic(fan);
            if (wantCut && !cancel.load())
                r.cutLocus = zermelo::cutLocus(fan);
        } catch (const std::exception& e) {
            r.error = diagnosticOf(e);
        }
        return r;
    });
    updateBusy();
}

void ScenarioDocument::startCorridor()
{
    if (!m_state.overlays.corridor || !m_field) {
        dropOverlay(m_corridorJob, m_corridor, m_corridor.corridor || m_corridor.error, m_revisions.corridor);
        return;
    }
    // The corridor adds the time from A and the time to go to B of each place: the second has no
    // meaning without a fixed arrival in a wind that changes with time, so there is none.
    if (refuseTimeVarying(m_corridorJob, m_corridor, m_revisions.corridor))
        return;
    const Scenario scenario = coreScenario(m_state, m_field, m_state.start);
    m_corridorCoarse = interacting();
    const GridSpec grid = viewGrid(m_state.view, m_corridorCoarse ? m_tuning.corridorCellsDragging : m_tuning.corridorCells);
    m_corridorJob.start([scenario, grid](const std::atomic<bool>& cancel) {
        CorridorResults r;
        if (validateScenario(scenario))
            return r;
        try {
            CorridorOptions o;
            o.fan.cancel = &cancel;
            Corridor c = nearOptimalCorridor(scenario, grid, o);
            if (c.complete)
                r.corridor = std::move(c);
        } catch (const std::exception& e) {
            r.error = diagnosticOf(e);
        }
        return r;
    });
    updateBusy();
}

} // namespace zermelo::model
