#include "main_window.h"

#include "export_limits.h"
#include "save_path.h"
#include "about_dialog.h"
#include "animation_controller.h"
#include "control_panel.h"
#include "core_text.h"
#include "csv_export.h"
#include "experiments.h"
#include "handout.h"
#include "headless_renderer.h"
#include "language.h"
#include "plane_export.h"
#include "plane_view.h"
#include "result_text.h"
#include "results_panel.h"
#include "scenario_file.h"
#include "scenario_file_controller.h"
#include "settings.h"
#include "time_plot.h"
#include "undo_shortcuts.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QResizeEvent>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QScrollArea>
#include <QSlider>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <optional>

namespace zermelo::ui {

namespace {

/// The size of an exported view, asked in a dialog starting from `initial`; none when cancelled.
std::optional<QSize> askExportSize(QWidget* parent, const QSize& initial)
{
    QDialog dialog(parent);
    dialog.setWindowTitle(MainWindow::tr("Export size"));
    auto* form = new QFormLayout(&dialog);
    auto* width = new QSpinBox(&dialog);
    auto* height = new QSpinBox(&dialog);
    for (QSpinBox* box : {width, height}) {
        box->setRange(model::kMinExportSide, model::kMaxExportSide);
        box->setSuffix(MainWindow::tr(" px"));
    }
    width->setValue(initial.width());
    height->setValue(initial.height());
    form->addRow(MainWindow::tr("Width"), width);
    form->addRow(MainWindow::tr("Height"), height);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted)
        return std::nullopt;
    return QSize(width->value(), height->value());
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent)
    , m_doc(new model::ScenarioDocument(this))
{
    setObjectName(QStringLiteral("mainWindow"));
    setLocale(model::interfaceLocale()); // the spin boxes' numbers (no group separator), see changeEvent
    if (const auto last = model::Settings().lastScenario())
        m_doc->loadState(*last, tr("Restore session"));
    m_doc->undoStack()->clear();
    buildCentral();
    buildDocks();
    buildStatusBar();
    m_animation = new AnimationController(m_doc, m_plane, m_timePlot, this);
    addToolBar(Qt::BottomToolBarArea, m_animation->toolBar());
    connect(m_animation, &AnimationController::status, this, &MainWindow::showStatus);
    connect(m_plane, &PlaneView::status, this, &MainWindow::showStatus);
    m_files = new ScenarioFileController(m_doc, [this] { return m_plane->visibleBox(); }, this);
    connect(m_files, &ScenarioFileController::refused, this, &MainWindow::showMessage);
    connect(m_files, &ScenarioFileController::succeeded, this, [this](const QString& status) {
        m_messageBar->hide();
        showStatus(status, false);
    });
    connect(m_files, &ScenarioFileController::currentFileChanged, this, &MainWindow::updateTitle);
    // A settings file that cannot be read, is corrupt or cannot be written: said once, in place.
    if (const QString problem = model::Settings().problem(); !problem.isEmpty())
        showMessage(problem);
    buildMenus();
    new UndoShortcuts(m_doc, this); // Ctrl+Z in a box: its typing, else the scenario
    connect(m_doc, &model::ScenarioDocument::scenarioChanged, this, &MainWindow::updateTitle);
    connect(m_doc, &model::ScenarioDocument::windFileWasReread, this,
            [this] { showStatus(tr("The wind file changed on disk and was read again"), false); });
    connect(m_doc->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    restoreSession();
    retranslateUi();
}

MainWindow::~MainWindow()
{
    // The document is a child QObject, destroyed only in ~QWidget, when this window is already
    // half gone; its undo stack still signals then (cleanChanged on destruction), so no signal of
    // the document may reach this window (or its controllers) any more.
    m_doc->undoStack()->disconnect(this);
    m_doc->disconnect(this);
    m_doc->disconnect(m_animation);
}

void MainWindow::buildCentral()
{
    // The plane view under a message bar that reports refused files in place (never a modal box).
    auto* central = new QWidget(this);
    auto* centralLayout = new QVBoxLayout(central);
    centralLayout->setContentsMargins(0, 0, 0, 0);
    centralLayout->setSpacing(0);
    m_messageBar = new QFrame(central);
    m_messageBar->setObjectName(QStringLiteral("messageBar"));
    m_messageBar->setStyleSheet(QStringLiteral("#messageBar { background: #fbe3e3; border-bottom: 1px solid #d9a0a0; }"));
    auto* messageLayout = new QHBoxLayout(m_messageBar);
    messageLayout->setContentsMargins(8, 4, 4, 4);
    m_messageLabel = new QLabel(m_messageBar);
    m_messageLabel->setObjectName(QStringLiteral("messageText"));
    m_messageLabel->setWordWrap(true);
    m_messageLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_messageLabel->setStyleSheet(QStringLiteral("color: #7a0000;"));
    auto* dismiss = new QToolButton(m_messageBar);
    dismiss->setAutoRaise(true);
    dismiss->setText(QStringLiteral("✕"));
    dismiss->setToolTip(tr("Dismiss the message"));
    connect(dismiss, &QToolButton::clicked, m_messageBar, &QWidget::hide);
    messageLayout->addWidget(m_messageLabel, 1);
    messageLayout->addWidget(dismiss, 0, Qt::AlignTop);
    m_messageBar->hide();
    m_plane = new PlaneView(m_doc, central);
    centralLayout->addWidget(m_messageBar);
    centralLayout->addWidget(m_plane, 1);
    setCentralWidget(central);
    setAcceptDrops(true);
}

void MainWindow::buildDocks()
{
    const auto dock = [this](const char* name, QWidget* content, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(this);
        d->setObjectName(QLatin1String(name));
        d->setWidget(content);
        addDockWidget(area, d);
        return d;
    };
    m_controls = new ControlPanel(m_doc, this);
    m_controls->installEventFilter(this);
    connect(m_controls, &ControlPanel::windOffsetChanged, m_plane, &PlaneView::setWindOffset);
    m_controlsScroll = new QScrollArea(this);
    m_controlsScroll->setObjectName(QStringLiteral("scenarioScroll"));
    m_controlsScroll->setWidget(m_controls);
    m_controlsScroll->setWidgetResizable(true);
    m_controlsScroll->setFrameShape(QFrame::NoFrame);
    m_controlsScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    m_controlsScroll->setMinimumWidth(200);
    dock("scenarioDock", m_controlsScroll, Qt::LeftDockWidgetArea);
    m_results = new ResultsPanel(m_doc, this);
    // Scrolled rather than cut where the rows outgrow the dock.
    auto* resultsScroll = new QScrollArea(this);
    resultsScroll->setObjectName(QStringLiteral("resultsScroll"));
    resultsScroll->setWidget(m_results);
    resultsScroll->setWidgetResizable(true);
    resultsScroll->setFrameShape(QFrame::NoFrame);
    resultsScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    resultsScroll->setMinimumWidth(200);
    dock("resultsDock", resultsScroll, Qt::RightDockWidgetArea);
    m_timePlot = new TimePlot(m_doc, this);
    dock("timePlotDock", m_timePlot, Qt::RightDockWidgetArea);
    // The layout follows the window's width (applyLayout), once the window has one.
    m_layoutTimer.setSingleShot(true);
    m_layoutTimer.setInterval(0);
    connect(&m_layoutTimer, &QTimer::timeout, this, [this] { applyLayout(false); });
}

QList<QDockWidget*> MainWindow::panelDocks() const
{
    QList<QDockWidget*> out;
    for (const char* name : {"scenarioDock", "resultsDock", "timePlotDock"})
        if (auto* d = findChild<QDockWidget*>(QLatin1String(name)))
            out << d;
    return out;
}

void MainWindow::applyLayout(bool force)
{
    const QList<QDockWidget*> docks = panelDocks();
    if (docks.size() != 3)
        return;
    QDockWidget *scenario = docks[0], *results = docks[1], *plot = docks[2];
    const bool compact = width() < kCompactBelowWidth;
    const bool changed = force || !m_compact || *m_compact != compact;
    m_compact = compact;
    if (changed) {
        for (QDockWidget* d : docks) {
            d->setFloating(false);
            // The side bar's tabs name the panels: no title bars under them.
            if (compact && !d->titleBarWidget()) {
                d->setTitleBarWidget(new QWidget(d));
            } else if (!compact && d->titleBarWidget()) {
                QWidget* bar = d->titleBarWidget();
                d->setTitleBarWidget(nullptr);
                delete bar;
            }
        }
        if (compact) {
            // One side bar: the panels as its tabs; the plane keeps the rest of the width.
            setTabPosition(Qt::RightDockWidgetArea, QTabWidget::North);
            addDockWidget(Qt::RightDockWidgetArea, scenario);
            tabifyDockWidget(scenario, results);
            tabifyDockWidget(results, plot);
            scenario->raise();
        } else {
            addDockWidget(Qt::LeftDockWidgetArea, scenario);
            addDockWidget(Qt::RightDockWidgetArea, results);
            splitDockWidget(results, plot, Qt::Vertical);
            resizeDocks({results, plot}, {height() * 55 / 100, height() * 35 / 100}, Qt::Vertical);
        }
        m_controls->setNarrow(compact || m_plane->presentationMode());
        retranslateUi(); // the tabs' titles are shorter than the docks'
    }
    if (compact) {
        // 27 % of the width for the side bar, its splitter included: the plane keeps over 70 %.
        resizeDocks({scenario}, {width() * 27 / 100}, Qt::Horizontal);
    } else if (changed) {
        const bool presentation = m_plane->presentationMode();
        // The scenario as wide as its controls need (fitScenarioWidth), a fifth on a projector.
        fitScenarioWidth();
        const int left = std::max(m_controlsScroll->minimumWidth(), presentation ? std::max(300, width() / 5) : 330);
        const int right = presentation ? std::max(320, width() / 4) : 330;
        resizeDocks({scenario, results}, {left, right}, Qt::Horizontal);
    }
}

void MainWindow::fitScenarioWidth()
{
    // In the wide layout the scenario dock is never narrower than its controls (Czech words are
    // longer, a parameter's row may widen them): a dock narrower than its controls would scroll.
    // In the side bar the controls fold to its width instead (ControlPanel::setNarrow).
    const int need = m_controls->minimumSizeHint().width() + m_controlsScroll->verticalScrollBar()->sizeHint().width() + 4;
    m_controlsScroll->setMinimumWidth(m_compact.value_or(false) ? 200 : need);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event)
{
    // The controls' layout changed (fonts, words, rows): the dock's least width follows.
    if (watched == m_controls && event->type() == QEvent::LayoutRequest)
        QTimer::singleShot(0, this, [this] { fitScenarioWidth(); });
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::resizeEvent(QResizeEvent* event)
{
    QMainWindow::resizeEvent(event);
    m_layoutTimer.start();
}

void MainWindow::togglePanels()
{
    const QList<QDockWidget*> docks = panelDocks();
    const bool anyShown = std::any_of(docks.begin(), docks.end(), [](const QDockWidget* d) { return d->isVisible(); });
    for (QDockWidget* d : docks)
        d->setVisible(!anyShown);
    if (!anyShown)
        applyLayout(true);
}

void MainWindow::buildStatusBar()
{
    m_cursorLabel = new QLabel(this);
    m_busyLabel = new QLabel(this);
    statusBar()->addPermanentWidget(m_busyLabel);
    statusBar()->addPermanentWidget(m_cursorLabel);
    connect(m_plane, &PlaneView::cursorMoved, this, [this](const QPointF& p) {
        m_cursorLabel->setText(std::isfinite(p.x()) ? tr("x = %1 km, y = %2 km").arg(model::formatNumber(p.x()), model::formatNumber(p.y()))
                                                    : QString());
    });
    connect(m_doc, &model::ScenarioDocument::busyChanged, this,
            [this](bool busy) { m_busyLabel->setText(busy ? tr("computing in the background…") : QString()); });
}

void MainWindow::restoreSession()
{
    model::Settings settings;
    m_animation->setSeconds(settings.animationSeconds());
    // The first start fits the screen it opens on (a projector's 1024 × 768 among them).
    QSize first(1500, 940);
    if (const QScreen* s = screen())
        first = first.boundedTo(s->availableGeometry().size() - QSize(16, 48));
    resize(first);
    restoreGeometry(settings.windowGeometry());
    restoreState(settings.windowState());
    setPresentationMode(settings.presentationMode());
    applyLayout(true);
}

void MainWindow::buildMenus()
{
    buildFileMenu();
    buildEditMenu();
    buildViewMenu();
    buildExperimentsMenu();
    buildHelpMenu();
}

void MainWindow::buildFileMenu()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* defaults = file->addAction(tr("&Default scenario"), this, &MainWindow::resetToDefaultScenario);
    defaults->setShortcut(QKeySequence::New);
    defaults->setToolTip(tr("The linear shear of the paper with h = 1 km, V = 10 km/h"));
    QAction* open = file->addAction(tr("&Open…"), m_files, &ScenarioFileController::openInteractive);
    open->setShortcut(QKeySequence::Open);
    open->setObjectName(QStringLiteral("fileOpen"));
    QAction* openWind = file->addAction(tr("Open wi&nd…"), this, &MainWindow::openWindFileInteractive);
    openWind->setObjectName(QStringLiteral("fileOpenWind"));
    openWind->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
    openWind->setToolTip(tr("Take the wind from a data file: CSV, NetCDF or GRIB on a regular grid"));
    openWind->setStatusTip(openWind->toolTip());
    openWind->setWhatsThis(tr("Opens a wind data file (CSV, NetCDF or GRIB, the format read from its content) as the "
                              "scenario's wind; Ctrl+Z goes back to the wind before it"));
    QMenu* recent = file->addMenu(tr("Open &recent"));
    recent->setObjectName(QStringLiteral("recentMenu"));
    recent->setToolTipsVisible(true);
    m_files->setRecentMenu(recent);
    QMenu* library = file->addMenu(tr("Open &library"));
    library->setObjectName(QStringLiteral("libraryMenu"));
    library->setToolTipsVisible(true);
    {
        // The bundled files, their titles and descriptions in the current language.
        for (const model::LibraryEntry& entry : model::libraryScenarios()) {
            QAction* a = library->addAction(entry.title);
            a->setObjectName(QStringLiteral("library_%1").arg(entry.name));
            a->setToolTip(entry.description);
            a->setStatusTip(entry.description);
            connect(a, &QAction::triggered, m_files, [this, path = entry.path] { m_files->open(path); });
        }
    }
    QAction* save = file->addAction(tr("&Save"), m_files, &ScenarioFileController::saveInteractive);
    save->setShortcut(QKeySequence::Save);
    save->setObjectName(QStringLiteral("fileSave"));
    QAction* saveAs = file->addAction(tr("Save &as…"), m_files, &ScenarioFileController::saveAsInteractive);
    saveAs->setShortcut(QKeySequence(tr("Ctrl+Shift+S")));
    saveAs->setObjectName(QStringLiteral("fileSaveAs"));
    file->addSeparator();
    QAction* exportView = file->addAction(tr("&Export view…"), this, &MainWindow::exportViewInteractive);
    exportView->setShortcut(QKeySequence(tr("Ctrl+E")));
    file->addAction(tr("Export optimal path as &CSV…"), this, &MainWindow::exportPathCsvInteractive)
        ->setShortcut(QKeySequence(tr("Ctrl+Shift+E")));
    file->addAction(tr("Export families and &wavefronts as CSV…"), this, &MainWindow::exportFamiliesCsvInteractive);
    QAction* handout = file->addAction(tr("Export &handout…"), this, [this] {
        const QString path = askSavePath(tr("Export handout"), tr("PDF document (*.pdf)"), QStringLiteral("handout.pdf"));
        if (path.isEmpty())
            return;
        QApplication::setOverrideCursor(Qt::WaitCursor);
        const HandoutResult written = writeHandout(m_doc->state(), path);
        QApplication::restoreOverrideCursor();
        showStatus(written ? tr("Exported %1").arg(QDir::toNativeSeparators(path)) : written.error, !written);
    });
    handout->setObjectName(QStringLiteral("fileExportHandout"));
    handout->setToolTip(tr("One A4 page of PDF for the class: the figure, the scenario, the results and the heading plot"));
    file->addAction(tr("Co&py view to clipboard"), this, &MainWindow::copyView)->setShortcut(QKeySequence(tr("Ctrl+Shift+C")));
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);
}

void MainWindow::buildEditMenu()
{
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_doc->undoStack()->createUndoAction(edit, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_doc->undoStack()->createRedoAction(edit, tr("&Redo"));
    redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
    edit->addAction(undo);
    edit->addAction(redo);
    // The no-fly zones (the plane's context menu has them too).
    edit->addSeparator();
    edit->addAction(m_plane->addCircleZoneAction());
    edit->addAction(m_plane->drawCircleZoneAction());
    edit->addAction(m_plane->addPolygonZoneAction());
    edit->addAction(m_plane->deleteZoneAction());
    edit->addAction(m_plane->clearZonesAction());
}

void MainWindow::buildViewMenu()
{
    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("Zoom &in"), this, [this] { m_plane->zoomBy(0.8); })->setShortcut(QKeySequence::ZoomIn);
    view->addAction(tr("Zoom &out"), this, [this] { m_plane->zoomBy(1.25); })->setShortcut(QKeySequence::ZoomOut);
    view->addAction(tr("&Reset view"), this, [this] { m_plane->resetView(); })->setShortcut(QKeySequence(tr("Ctrl+0")));
    QAction* fit = view->addAction(tr("&Fit to paths"), this, [this] { m_plane->fitToPaths(); });
    fit->setObjectName(QStringLiteral("fitToPaths"));
    fit->setShortcut(QKeySequence(tr("Ctrl+F")));
    fit->setToolTip(tr("Frame A, B and every curve shown"));
    view->addSeparator();
    QAction* legendAction = view->addAction(tr("Show &legend"));
    legendAction->setCheckable(true);
    legendAction->setChecked(m_plane->legendShown());
    connect(legendAction, &QAction::toggled, m_plane, &PlaneView::setLegendShown);
    m_presentationAction = view->addAction(tr("&Presentation mode"));
    m_presentationAction->setObjectName(QStringLiteral("presentationMode"));
    m_presentationAction->setCheckable(true);
    m_presentationAction->setChecked(m_plane->presentationMode());
    m_presentationAction->setShortcut(QKeySequence(tr("F5")));
    m_presentationAction->setToolTip(tr("Large fonts and thick lines for a projector"));
    // F5 (the menu) goes full screen as well; setPresentationMode() alone keeps the window's size.
    connect(m_presentationAction, &QAction::toggled, this, [this](bool on) {
        setPresentationMode(on);
        if (on != isFullScreen())
            setWindowState(on ? windowState() | Qt::WindowFullScreen : windowState() & ~Qt::WindowFullScreen);
    });
    QAction* panels = view->addAction(tr("Show or hide the side &panels"), this, &MainWindow::togglePanels);
    panels->setObjectName(QStringLiteral("togglePanels"));
    panels->setShortcut(QKeySequence(tr("F9")));
    panels->setToolTip(tr("The whole window for the plane, and back"));
    buildLanguageMenu(view);
    view->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        view->addAction(dock->toggleViewAction());
}

void MainWindow::buildLanguageMenu(QMenu* view)
{
    QMenu* menu = view->addMenu(tr("&Language"));
    menu->setObjectName(QStringLiteral("languageMenu"));
    auto* group = new QActionGroup(menu);
    const model::Language chosen = model::Settings().language();
    // The languages by their own names, so that one can find one's way back from either.
    const std::pair<model::Language, QString> entries[] = {{model::Language::System, tr("&System default")},
                                                    {model::Language::English, QStringLiteral("&English")},
                                                    {model::Language::Czech, QStringLiteral("Če&ština")}};
    for (const auto& [language, text] : entries) {
        QAction* a = menu->addAction(text);
        a->setObjectName(QStringLiteral("language_%1").arg(model::languageCode(language)));
        a->setCheckable(true);
        a->setChecked(language == chosen);
        group->addAction(a);
        connect(a, &QAction::triggered, this, [language] {
            model::Settings().setLanguage(language);
            model::applyLanguage(language); // QEvent::LanguageChange follows through the event loop
        });
    }
    menu->actions().constFirst()->setToolTip(tr("Czech for a Czech or Slovak system locale, English otherwise"));
}

void MainWindow::buildExperimentsMenu()
{
    QMenu* exp = menuBar()->addMenu(tr("E&xperiments"));
    QMenu* group = nullptr;
    QString groupName;
    m_experimentTitles.clear();
    for (const model::Experiment& e : model::experiments()) {
        m_experimentTitles.emplace_back(e.id, e.state.title);
        if (e.group != groupName) {
            groupName = e.group;
            group = exp->addMenu(groupName);
        }
        QAction* a = group->addAction(e.title);
        a->setObjectName(QStringLiteral("experiment_%1").arg(e.id));
        a->setToolTip(e.description);
        a->setStatusTip(e.description);
        connect(a, &QAction::triggered, this, [this, state = e.state, title = e.title] {
            m_doc->loadState(state, tr("Experiment: %1").arg(title));
            m_files->setCurrentFile(QString()); // Save asks where, rather than overwriting the open file
        });
    }
}

void MainWindow::buildHelpMenu()
{
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* theory = help->addAction(tr("&Why several extremals? Conjugate points, caustic, cut locus"), this, [this] {
        auto* box = new QMessageBox(QMessageBox::Information, tr("Conjugate points, the caustic and the cut locus"),
                                    model::theoryExplanation(*m_doc), QMessageBox::Close, this);
        box->setObjectName(QStringLiteral("theoryExplanation"));
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->setModal(false); // the window stays usable beside it: drag A while reading
        box->show();
    });
    theory->setObjectName(QStringLiteral("showTheoryExplanation"));
    help->addAction(tr("&About Zermelo Navigator"), this, [this] { showAboutBox(this); });
}

void MainWindow::retranslateUi()
{
    // As tabs of the narrow layout's side bar the titles are short.
    const bool tabs = m_compact.value_or(false);
    const std::pair<const char*, QString> docks[] = {{"scenarioDock", tr("Scenario")},
                                                     {"resultsDock", tr("Results")},
                                                     {"timePlotDock", tabs ? tr("Heading") : tr("Heading and ground speed")}};
    for (const auto& [name, title] : docks)
        if (auto* dock = findChild<QDockWidget*>(QLatin1String(name)))
            dock->setWindowTitle(title);
    m_animation->retranslateUi();
    updateTitle();
}

void MainWindow::changeEvent(QEvent* event)
{
    QMainWindow::changeEvent(event);
    if (event->type() != QEvent::LanguageChange)
        return;
    // Numbers in the new language: a widget keeps the locale it was made with (QLocale::setDefault
    // reaches none), and the spin boxes format and parse by it. Set on the window, it reaches every
    // child that has none of its own, the controls made below among them.
    setLocale(model::interfaceLocale());
    // The menus are built anew (their texts, the experiments, the recent files), and so are the
    // controls, which hold no state of their own beyond what syncs from the document.
    const QList<QMenu*> menus = menuBar()->findChildren<QMenu*>(QString(), Qt::FindDirectChildrenOnly);
    menuBar()->clear();
    qDeleteAll(menus);
    const auto before = m_experimentTitles;
    buildMenus();
    // An experiment's title (the document's, as it was loaded) is shown in the new language.
    for (const auto& [id, old] : before)
        for (const auto& [newId, title] : m_experimentTitles)
            if (newId == id && !old.isEmpty()) {
                for (QString& shown : m_shownTitles)
                    if (shown == old)
                        shown = title;
                m_shownTitles.insert(old, title);
            }
    const int windTime = m_controls->windTimeSlider()->value(); // the wind's time shown stays
    m_controls = new ControlPanel(m_doc, m_controlsScroll);
    connect(m_controls, &ControlPanel::windOffsetChanged, m_plane, &PlaneView::setWindOffset);
    m_controls->windTimeSlider()->setValue(windTime);
    m_controlsScroll->setWidget(m_controls); // deletes the old panel
    m_controls->installEventFilter(this);
    setPresentationMode(m_plane->presentationMode()); // the panel's fonts, and the docks' widths for its words
    retranslateUi();
}

void MainWindow::updateTitle()
{
    const model::ScenarioState& st = m_doc->state();
    const FieldPreset* preset = findPreset(st.fieldName);
    const QString what = !st.title.isEmpty() ? m_shownTitles.value(st.title, st.title)
        : preset                             ? model::presetTitle(*preset)
        : st.isExpression()                  ? tr("Custom wind")
                                             : QString();
    // "[*]" is where Qt shows the modified marker.
    const QString name = m_files->currentFile().isEmpty() ? what : tr("%1 (%2)").arg(QFileInfo(m_files->currentFile()).fileName(), what);
    setWindowTitle(tr("%1 — Zermelo Navigator").arg(name + QStringLiteral("[*]")));
    setWindowModified(!m_doc->undoStack()->isClean());
}

void MainWindow::setPresentationMode(bool on)
{
    if (m_presentationAction && m_presentationAction->isChecked() != on) {
        const QSignalBlocker quiet(m_presentationAction);
        m_presentationAction->setChecked(on);
    }
    m_plane->setPresentationMode(on);
    m_timePlot->setPresentationMode(on);
    m_results->setPresentationMode(on);
    // 30 % larger on a projector (17 px for the usual 10 pt): a side bar of 27 % of 1024 px still
    // holds every control without scrolling sideways.
    QFont f = QApplication::font();
    if (on)
        f.setPointSizeF(f.pointSizeF() * 1.3);
    m_controls->setFont(f);
    m_controls->setNarrow(on || m_compact.value_or(false)); // one column of the larger check boxes
    if (m_compact)
        applyLayout(true); // the panels' widths for the new fonts
}

QImage MainWindow::renderView(const QSize& size) { return renderPlane(*m_plane, size); }

bool MainWindow::exportView(const QString& path, const QSize& size, QString* error)
{
    return exportPlane(*m_plane, path, size, error);
}

QString MainWindow::solutionSummary() const { return model::resultSummary(*m_doc); }

void MainWindow::resetToDefaultScenario()
{
    m_doc->loadState(model::ScenarioState::defaults(), tr("Default scenario"));
    m_files->setCurrentFile(QString());
}

void MainWindow::saveSession()
{
    model::Settings settings;
    model::ScenarioState st = m_doc->state();
    st.view = m_plane->visibleBox();
    settings.setLastScenario(st);
    settings.setWindowGeometry(saveGeometry());
    settings.setWindowState(saveState());
    settings.setPresentationMode(m_plane->presentationMode());
    settings.setAnimationSeconds(m_animation->seconds());
    settings.sync();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    saveSession();
    QMainWindow::closeEvent(event);
}

bool MainWindow::openScenarioFile(const QString& path) { return m_files->open(path); }
bool MainWindow::saveScenarioFile(const QString& path) { return m_files->save(path); }
const QString& MainWindow::currentFile() const { return m_files->currentFile(); }
QStringList MainWindow::recentFiles() { return m_files->recentFiles(); }

void MainWindow::openWindFileInteractive()
{
    model::Settings settings;
    QString dir = settings.scenarioDirectory();
    if (dir.isEmpty() || !QDir(dir).exists())
        dir = QDir::homePath();
    // The format is read from the file's first bytes, so "All files" opens any name.
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open wind"), dir, tr("Wind files (*.csv *.nc *.nc4 *.grib *.grib2 *.grb *.grb2);;All files (*)"));
    if (!path.isEmpty())
        openWindFile(path);
}

bool MainWindow::openWindFile(const QString& path)
{
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const model::WindFileOpened opened = m_doc->openWindFile(path);
    QApplication::restoreOverrideCursor();
    if (!opened.ok) {
        showMessage(opened.error);
        return false;
    }
    m_messageBar->hide();
    QString status = tr("The wind from %1").arg(QFileInfo(path).fileName());
    if (opened.movedPoints)
        status += QStringLiteral("; ") + tr("A and B were outside the data and were moved inside it");
    if (opened.movedDepart)
        status += QStringLiteral("; ") + tr("the departure was moved to the start of the data's time span");
    showStatus(status, false);
    return true;
}

QString MainWindow::messageText() const { return m_messageBar->isHidden() ? QString() : m_messageLabel->text(); }

void MainWindow::showMessage(const QString& text)
{
    m_messageLabel->setText(text);
    m_messageBar->show();
    showStatus(text, true);
}

bool MainWindow::waitUntilIdle(int timeoutMs) { return settle(*m_plane, *m_doc, timeoutMs); }

void MainWindow::setRenderSize(const QSize& size) { layOutAt(*m_plane, size); }

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (!ScenarioFileController::droppedScenario(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QString path = ScenarioFileController::droppedScenario(event->mimeData());
    if (path.isEmpty())
        return;
    event->acceptProposedAction();
    m_files->open(path);
}

void MainWindow::showStatus(const QString& text, bool error)
{
    statusBar()->setStyleSheet(error ? QStringLiteral("QStatusBar { color: #a00000; }") : QString());
    statusBar()->showMessage(text, 8000);
}

QString MainWindow::askSavePath(const QString& title, const QString& filter, const QString& suggested)
{
    model::Settings settings;
    QString dir = settings.exportDirectory();
    if (dir.isEmpty() || !QDir(dir).exists())
        dir = QDir::homePath();
    QString selected;
    const QString answered = QFileDialog::getSaveFileName(this, title, QDir(dir).filePath(suggested), filter, &selected);
    if (answered.isEmpty())
        return {};
    // A bare name takes the chosen filter's suffix; the dialog asked before replacing the name it
    // was given, not the name with the suffix: that is asked here.
    const QString path = model::withFilterSuffix(answered, selected);
    if (path != answered && QFileInfo::exists(path)
        && QMessageBox::question(this, title, tr("%1 already exists. Replace it?").arg(QDir::toNativeSeparators(path)))
               != QMessageBox::Yes)
        return {};
    settings.setExportDirectory(QFileInfo(path).absolutePath());
    return path;
}

void MainWindow::exportViewInteractive()
{
    QString path = askSavePath(tr("Export view"), tr("PNG image (*.png);;PDF document (*.pdf);;SVG drawing (*.svg)"),
                               QStringLiteral("zermelo.png"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".png"); // no filter named one
    model::Settings settings;
    const std::optional<QSize> asked = askExportSize(this, settings.exportSize());
    if (!asked)
        return;
    const QSize size = *asked;
    settings.setExportSize(size);
    QString error;
    if (exportView(path, size, &error))
        showStatus(tr("Exported %1").arg(QDir::toNativeSeparators(path)), false);
    else
        showStatus(error, true);
}

void MainWindow::exportPathCsvInteractive()
{
    const QString path = askSavePath(tr("Export optimal path"), tr("CSV table (*.csv)"), QStringLiteral("optimal_path.csv"));
    if (path.isEmpty())
        return;
    QString error;
    if (model::writePathCsv(*m_doc, path, &error))
        showStatus(tr("Exported %1").arg(QDir::toNativeSeparators(path)), false);
    else
        showStatus(error, true);
}

void MainWindow::exportFamiliesCsvInteractive()
{
    const QString path = askSavePath(tr("Export families and wavefronts"), tr("CSV table (*.csv)"), QStringLiteral("families.csv"));
    if (path.isEmpty())
        return;
    m_doc->waitForIdle(model::kIdleTimeoutMs);
    QString error;
    if (model::writeFamiliesCsv(*m_doc, path, &error))
        showStatus(tr("Exported %1").arg(QDir::toNativeSeparators(path)), false);
    else
        showStatus(error, true);
}

void MainWindow::copyView()
{
    QApplication::clipboard()->setImage(renderView(m_plane->size()));
    showStatus(tr("The view was copied to the clipboard."), false);
}

} // namespace zermelo::ui
