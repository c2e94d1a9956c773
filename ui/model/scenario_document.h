/// The document of the window: the scenario being edited, its undo stack, and everything computed
/// from it (the optimal path, the baselines, the families, the wavefronts, the time-to-go map).
#pragma once

#include "async_job.h"
#include "overlay_tuning.h"
#include "scenario_state.h"

#include <zermelo/flights/baselines.hpp>
#include <zermelo/theory/caustic.hpp>
#include <zermelo/value/corridor.hpp>
#include <zermelo/flights/families.hpp>
#include <zermelo/value/time_to_go_map.hpp>
#include <zermelo/flights/wavefronts.hpp>
#include <zermelo/base/solution.hpp>
#include <zermelo/search/solver.hpp>

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

namespace zermelo::model {

/// What ScenarioDocument::openWindFile did.
struct WindFileOpened {
    bool ok = false;
    QString error;            ///< why not: the reader's message, naming the file and the line or variable
    bool movedPoints = false; ///< A or B lay outside the data: both were moved inside it
    bool movedDepart = false; ///< the departure lay outside the data's time span: it was moved to its start
};

/// A start point's answer: the extra start points of the experiments each get one.
struct StartSolution {
    Vec2 start;
    Solution solution;
};

/// What the A-dependent background job produces.
struct FlightResults {
    std::optional<BaselineResult> pursuit;
    std::optional<BaselineResult> straightTrack;
    Family fan;
    std::vector<Wavefront> fronts;
    /// The clock time (h) the fan, its fronts and the baselines left A at: the departure they were
    /// computed for (in a wind that changes with time the fronts are the isochrones of leaving then).
    double depart = 0.0;
    Diagnostic error; ///< why the fan or the fronts could not be computed (None when they were)
};

/// The backward family into B.
struct BackwardResults {
    Family family;
    /// In a wind that changes with time, the clock time (h) of the members' arrival at B: that of
    /// the optimal path, depart + T (the family into B of another arrival is another family).
    std::optional<double> arrival;
    /// In a wind that changes with time, not computed because there is no optimal path to take
    /// the arrival time from (not a failure: the legend says so).
    bool noArrival = false;
    Diagnostic error; ///< why it could not be computed (None when it was)
};

/// The time-to-go map and its isochrones.
struct MapResults {
    std::optional<TimeToGoMap> map;
    std::vector<Isoline> isochrones;
    /// The map holds the time from A departing at `depart` (h after it), T(A → x), not the time to
    /// go to B: in a wind that changes with time the time to go depends on when the airship is at
    /// a place (core/MATH.md § The grid in time), the time from A does not.
    bool fromStart = false;
    double depart = 0.0; ///< the departure the time from A is counted from (fromStart)
    Diagnostic error; ///< why the map could not be computed (None when it was, or was not asked for)
};

/// The caustic and the cut locus of the fan of extremals from A (with their Jacobi fields).
struct TheoryResults {
    std::optional<Caustic> caustic;
    std::optional<CutLocus> cutLocus;
    double depart = 0.0; ///< the clock time (h) the fan left A at
    Diagnostic error; ///< why they could not be computed (None when they were, or were not asked for)
};

/// The near-optimal corridor A → B over the view.
struct CorridorResults {
    std::optional<Corridor> corridor;
    Diagnostic error; ///< why it could not be computed (None when it was, or was not asked for)
};

/// Revision numbers of what the document holds: each grows whenever its part changes, so a view
/// rebuilds only the parts that did (never equal for two different contents of a part).
struct Revisions {
    quint64 state = 0;    ///< state(): any edit, undo, load
    quint64 field = 0;    ///< field(), fieldError(): the wind (its preset, parameters, expressions, V)
    quint64 solution = 0; ///< solution(), extraSolutions(), stalePath(), solving()
    quint64 flights = 0;  ///< flights()
    quint64 backward = 0; ///< backwardFamily()
    quint64 map = 0;      ///< mapResults()
    quint64 theory = 0;   ///< theory()
    quint64 corridor = 0; ///< corridor()
};

/// Owns the ScenarioState and the QUndoStack. Every edit is a command; edits of the same kind
/// between beginInteraction() and endInteraction() (a mouse drag, a slider drag) merge into one
/// undo step. The optimal path is solved on every change: synchronously where a closed form
/// applies (linear shear with B on y = 0, calm, uniform wind: microseconds; none with no-fly
/// zones), otherwise in the background. Families, wavefronts, baselines and the map always run in the background.
class ScenarioDocument : public QObject {
    Q_OBJECT

public:
    /// Edit kinds; commands of the same kind within one interaction merge.
    enum class EditKind { Start = 1, Target, Airspeed, Parameter, Field, Overlays, Wavefronts, Whole, Expression, Depart, Obstacles };

    explicit ScenarioDocument(QObject* parent = nullptr);
    ~ScenarioDocument() override;

    const ScenarioState& state() const { return m_state; }
    QUndoStack* undoStack() { return &m_undo; }

    /// The wind field, or null when the parameters are invalid (see fieldError()).
    const WindFieldPtr& field() const { return m_field; }
    const Diagnostic& fieldError() const { return m_fieldError; }
    /// The wind changes with time (a field that is not stationary()): the fan from A, its fronts,
    /// caustic and cut locus and the baselines leave A at the departure; the family into B arrives
    /// when the optimal path does (none without one: BackwardResults::noArrival); the map is the
    /// time from A departing then (MapResults::fromStart). The corridor, which needs the time to go
    /// to B of every place, is not computed: its results hold the core's WindNotStationary as
    /// their error, which overlayError() does not report (the legend says so).
    bool timeVarying() const { return m_field && !m_field->stationary(); }
    /// For a custom wind, where it is not finite in the view (scanExpressionField over 97 × 97
    /// samples and the poles between them, redone when the field or the view changes):
    /// ExpressionNotFiniteAt ("u = x/0 is not finite at x = -2.5 km, y = -2.5 km (division by
    /// zero?)") or ExpressionSingularNear ("u = 5/(x+1) is not finite near x = -1 km, …: the wind
    /// has a singularity in view"); else None.
    const Diagnostic& fieldWarning() const { return m_fieldWarning; }

    /// The solution for A. While a background solve runs, status is Cancelled-free NotFound with
    /// solving() true and the path of the previous solution in stalePath() (drawn as a ghost).
    const Solution& solution() const { return m_solution; }
    bool solving() const { return m_solving; }
    const std::vector<PathSample>& stalePath() const { return m_stalePath; }
    const std::vector<StartSolution>& extraSolutions() const { return m_extraSolutions; }

    const FlightResults& flights() const { return m_flights; }
    bool flightsCurrent() const { return m_flightsCurrent; }
    const Family& backwardFamily() const { return m_backward.family; }
    const Diagnostic& backwardError() const { return m_backward.error; }
    const BackwardResults& backwardResults() const { return m_backward; }
    /// The time-to-go map of the view from the fan into B (in a wind that changes with time the
    /// time from A, from the fan from A: MapResults::fromStart).
    const MapResults& mapResults() const { return m_map; }
    /// The time-to-go maps asked for and computed so far, on the full grid (or fan) and on the
    /// coarse one of a drag, and how many of them were computed on the document's own thread
    /// (none: they run in the background). Counts of calls, for the tests of a drag's work.
    struct MapWork {
        int requestedFull = 0, requestedCoarse = 0;
        int computedFull = 0, computedCoarse = 0, computedOnOwnThread = 0;
    };
    MapWork mapWork() const;
    const TheoryResults& theory() const { return m_theory; }
    const CorridorResults& corridor() const { return m_corridor; }
    /// The first reason an overlay that is switched on could not be computed (None when all were;
    /// an overlay not computed because the wind changes with time is not a failure).
    const Diagnostic& overlayError() const;
    const Revisions& revisions() const { return m_revisions; }
    /// The numbers the overlays are computed with.
    const OverlayTuning& overlayTuning() const { return m_tuning; }
    /// The work each shooting search of the document's solves may do (the core's default unless
    /// set; a test lowers it to reach a budget's end quickly, under a sanitizer too).
    void setSearchBudget(const SearchBudget& budget) { m_searchBudget = budget; }
    /// Nanoseconds spent in the solves made on the calling thread (the closed forms), so far.
    qint64 solveNanoseconds() const { return m_solveNanoseconds; }
    /// The wavefront times in use: the chosen ones, or quarters of the optimal time.
    std::vector<double> wavefrontTimesInUse() const;

    /// Some background computation is running or queued.
    bool busy() const;
    /// Processes events until no background work is left (tests, exports); false on timeout.
    bool waitForIdle(int timeoutMs = 30000);

    // Edits. Each pushes one undoable command (nothing when the value is unchanged).
    void beginInteraction();
    void endInteraction();
    bool interacting() const { return m_token != 0; }
    void setStart(const Vec2& p);
    void setTarget(const Vec2& p);
    void setAirspeed(double v);
    /// The departure time (h, on the wind's clock); a value validateState refuses is ignored.
    void setDepart(double t0);
    void setFieldName(const std::string& name);    ///< switches preset, its parameters at their defaults
    void setParameter(const std::string& key, double value);
    /// Switches to (or edits) the custom wind u(x, y), v(x, y) with these named constants, as one
    /// undo step. Expressions the core refuses are refused here too (false, nothing pushed), so the
    /// field in effect stays the last good one; the caller shows the error.
    bool setExpressions(const std::string& u, const std::string& v, const ParameterMap& parameters);
    /// Makes the wind the one read from the file at `path` (a file or a ":/…" resource), as one
    /// undo step: the view framed on the data's extent, A and B (when either is outside it) moved
    /// to the points 25 % and 75 % across its middle line, the extra starts outside it dropped, and
    /// the departure (when the wind changes with time and it lies outside the data's time span)
    /// moved to the span's start. A file that cannot be read changes nothing (the undo stack
    /// included) and says why.
    WindFileOpened openWindFile(const QString& path);
    /// The wind file was read again, the last time the field was rebuilt, because it had changed on
    /// disk since it was first read (see loadWindField).
    bool windFileReread() const { return m_windFileReread; }
    void setOverlays(const Overlays& overlays);
    /// Replaces the no-fly zones (an added, moved, resized, reshaped, deleted zone, or none) as
    /// one undo step, `undoText` naming it; within an interaction the edits merge into one. Zones
    /// the core refuses (validateObstacles: a radius ≤ 0, a polygon crossing itself, too many
    /// zones) are refused here too: nothing is pushed and the refusal is returned. A or B inside
    /// a zone is not refused: the scenario is then invalid and the plane says why, as for any
    /// scenario validateScenario refuses.
    std::optional<Diagnostic> setObstacles(const Obstacles& obstacles, const QString& undoText);
    void setWavefrontTimes(const std::vector<double>& times);
    /// Replaces the whole scenario (experiments, reset, loading) as one undo step, view included.
    void loadState(const ScenarioState& state, const QString& undoText);

    /// Not undoable: the visible box (km) as the view reports it. Recomputes view-bounded overlays.
    void setView(const Box& view);

    /// Used by the undo commands only.
    void applyState(const ScenarioState& state, bool affectsView);

signals:
    void scenarioChanged();  ///< the state changed (edit, undo, redo, load)
    void viewChanged();      ///< the view box changed by the document (load, undo of a load), not by setView()
    void solutionChanged();  ///< solution(), extraSolutions() changed
    void overlaysChanged();  ///< flights(), backwardFamily(), mapResults(), theory(), corridor() changed
    void busyChanged(bool busy);
    /// An interaction began or ended (views draw its frames faster, and the last one in full).
    void interactionChanged(bool interacting);
    void fieldWarningChanged(); ///< fieldWarning() changed
    void windFileWasReread();   ///< the field was rebuilt from a wind file that had changed on disk

private:
    void push(ScenarioState next, const QString& text, EditKind kind, bool affectsView = false);
    void resolve();
    void acceptSolutions(Solution main, std::vector<StartSolution> extras);
    void startFlights();
    void startBackward();
    void startMap();
    void startTheory();
    void startCorridor();
    /// An overlay switched off: its job cancelled, and what it showed (when `shown`) emptied
    /// with its revision raised.
    template <class Job, class Results>
    void dropOverlay(Job& job, Results& results, bool shown, quint64& revision);
    void updateBusy();
    void scanField();
    /// In a wind that changes with time: cancels `job` and leaves `results` empty with the core's
    /// WindNotStationary as their error (raising `revision` when that changes them); false otherwise.
    template <class Job, class Results>
    bool refuseTimeVarying(Job& job, Results& results, quint64& revision);
    Box overlayBounds() const;

    ScenarioState m_state;
    OverlayTuning m_tuning;
    SearchBudget m_searchBudget;
    QUndoStack m_undo;
    quint64 m_token = 0;
    int m_applying = 0; ///< inside applyState: edits are refused (see push)
    quint64 m_tokenCounter = 0;

    WindFieldPtr m_field;
    Diagnostic m_fieldError;
    Diagnostic m_fieldWarning;
    bool m_windFileReread = false;

    Solution m_solution;
    bool m_solving = false;
    std::vector<PathSample> m_stalePath;
    std::vector<StartSolution> m_extraSolutions;

    FlightResults m_flights;
    bool m_flightsCurrent = false;
    bool m_flightsCoarse = false;
    BackwardResults m_backward;
    MapResults m_map;
    bool m_mapCoarse = false;
    struct MapCounters {
        std::atomic<int> full{0}, coarse{0}, onOwnThread{0};
    };
    int m_mapRequestsFull = 0, m_mapRequestsCoarse = 0;
    std::shared_ptr<MapCounters> m_mapCounters = std::make_shared<MapCounters>();
    TheoryResults m_theory;
    bool m_theoryCoarse = false;
    CorridorResults m_corridor;
    bool m_corridorCoarse = false;
    Revisions m_revisions;
    qint64 m_solveNanoseconds = 0;
    bool m_lastBusy = false;

    struct SolveResults {
        Solution main;
        std::vector<StartSolution> extras;
    };
    AsyncJob<SolveResults> m_solveJob;
    AsyncJob<FlightResults> m_flightJob;
    AsyncJob<BackwardResults> m_backwardJob;
    AsyncJob<MapResults> m_mapJob;
    AsyncJob<TheoryResults> m_theoryJob;
    AsyncJob<CorridorResults> m_corridorJob;
};

/// Solves one start without throwing (exceptions become InvalidInput), each shooting search within
/// `budget`.
Solution solveSafely(const Scenario& scenario, const std::atomic<bool>* cancel, const SearchBudget& budget = {});

} // namespace zermelo::model
