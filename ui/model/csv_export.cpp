#include "csv_export.h"

#include <zermelo/numerics/dynamics.hpp>

#include <QCoreApplication>
#include <QDir>
#include <QSaveFile>
#include <QTextStream>

namespace zermelo::model {

namespace {

/// The translation context of the CSV export messages.
struct CsvExport {
    Q_DECLARE_TR_FUNCTIONS(zermelo::model::CsvExport)
};

QString num(double v) { return std::isfinite(v) ? QString::number(v, 'g', 12) : QString(); }
/// Headings in the CSV files are radians in [0, 2π), as on the command line.
double rad(double beta) { return wrapAngle(beta); }

/// Writes the whole table and commits. A short write (a full disk, a file size limit) is an error:
/// QTextStream on the file itself would drop the rest silently and commit half a file.
bool finish(QSaveFile& file, const QString& path, const QByteArray& bytes, QString* error)
{
    if (file.write(bytes) != bytes.size()) {
        const QString reason = file.error() != QFileDevice::NoError ? file.errorString() : CsvExport::tr("the disk is full");
        file.cancelWriting();
        if (error)
            *error = CsvExport::tr("Could not write %1: %2").arg(QDir::toNativeSeparators(path), reason);
        return false;
    }
    if (!file.commit()) {
        if (error)
            *error = CsvExport::tr("Could not write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
        return false;
    }
    return true;
}

bool open(QSaveFile& file, const QString& path, QString* error)
{
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
        if (error)
            *error = CsvExport::tr("Could not open %1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
        return false;
    }
    return true;
}

} // namespace

bool writePathCsv(const ScenarioDocument& doc, const QString& path, QString* error)
{
    const Solution& s = doc.solution();
    if (!s || !s.best() || !doc.field()) {
        if (error)
            *error = CsvExport::tr("There is no optimal path to export.");
        return false;
    }
    QSaveFile file(path);
    if (!open(file, path, error))
        return false;
    QByteArray bytes;
    QTextStream out(&bytes, QIODevice::WriteOnly);
    // beta in radians as the command line's JSON gives it, beta_deg in degrees as the window shows it;
    // clock the time on the wind's clock (depart + t), last, so that readers of the older columns keep working.
    out << "t,x,y,beta,u,v,ground_speed,H,beta_deg,clock\n";
    const WindField& field = *doc.field();
    const double V = doc.state().airspeed;
    for (const PathSample& p : s.best()->path) {
        const double clock = doc.state().depart + p.t; // the wind is felt at the clock time
        const Vec2 w = field.velocity(p.position(), clock);
        const double g = groundVelocity(field, V, p.position(), p.beta, clock).norm();
        out << num(p.t) << ',' << num(p.x) << ',' << num(p.y) << ',' << num(rad(p.beta)) << ',' << num(w.x()) << ','
            << num(w.y()) << ',' << num(g) << ',' << num(hamiltonian(field, V, p.position(), p.beta, clock)) << ','
            << num(rad(p.beta) * 180.0 / kPi) << ',' << num(clock) << '\n';
    }
    out.flush();
    return finish(file, path, bytes, error);
}

bool writeFamiliesCsv(const ScenarioDocument& doc, const QString& path, QString* error)
{
    QSaveFile file(path);
    if (!open(file, path, error))
        return false;
    QByteArray bytes;
    QTextStream out(&bytes, QIODevice::WriteOnly);
    // clock, last: the time on the wind's clock of each row, the departure plus t from A, the
    // arrival minus t into B (empty for the family into B of a steady wind, which has no arrival).
    // stopped_by_zone and diffracted_at_zone, after clock: a family member's no-fly zone (from 1,
    // 0 for none) where it stops and whose boundary it leaves (a member of a fan round a zone);
    // on a wavefront's rows the zone its fan goes round (0: the family's own front); empty on
    // the other rows.
    out << "kind,member,heading,t,x,y,clock,stopped_by_zone,diffracted_at_zone\n";
    const auto zoneCell = [](int zone) { return zone >= 0 ? QString::number(zone) : QString(); };
    const auto writePath = [&](const char* kind, std::size_t member, double heading, const std::vector<PathSample>& p,
                               double origin, double sense, int stopped = -1, int diffracted = -1) {
        for (const PathSample& s : p)
            out << kind << ',' << member << ',' << (std::isfinite(heading) ? num(rad(heading)) : QString()) << ','
                << num(s.t) << ',' << num(s.x) << ',' << num(s.y) << ',' << (std::isfinite(origin) ? num(origin + sense * s.t) : QString())
                << ',' << zoneCell(stopped) << ',' << zoneCell(diffracted) << '\n';
    };
    // A family's own members, numbered from 0, then the members of its fans round the zones.
    const auto writeFamily = [&](const char* kind, const Family& family, double origin, double sense) {
        std::size_t k = 0;
        for (const FamilyMember& m : family.members)
            writePath(kind, k++, m.heading, m.path, origin, sense, m.stoppedByZone, m.diffractedAt);
        for (const DiffractedFan& fan : family.diffracted)
            for (const FamilyMember& m : fan.members)
                writePath(kind, k++, m.heading, m.path, origin, sense, m.stoppedByZone, m.diffractedAt);
    };
    const Overlays& ov = doc.state().overlays;
    const Solution& s = doc.solution();
    const double depart = doc.state().depart;
    for (std::size_t k = 0; k < s.candidates.size(); ++k)
        if (k == 0 || ov.otherExtremals)
            writePath(k == 0 ? "optimal" : "other", k, s.candidates[k].headingStart, s.candidates[k].path, depart, 1.0);
    if (ov.backwardFamily)
        writeFamily("backward", doc.backwardFamily(), doc.backwardResults().arrival.value_or(kNaN), -1.0);
    const FlightResults& fl = doc.flights();
    if (ov.forwardFan)
        writeFamily("forward", fl.fan, fl.depart, 1.0);
    if (ov.wavefronts) {
        std::size_t member = 0;
        const auto writeFront = [&](double time, const std::vector<Vec2>& segment, int zone) {
            for (const Vec2& p : segment)
                out << "wavefront," << member << ",," << num(time) << ',' << num(p.x()) << ',' << num(p.y()) << ','
                    << num(fl.depart + time) << ",," << zone << '\n';
            ++member;
        };
        for (const Wavefront& w : fl.fronts) {
            for (const auto& segment : w.segments)
                writeFront(w.time, segment, 0);
            for (std::size_t k = 0; k < w.diffracted.size(); ++k)
                writeFront(w.time, w.diffracted[k], k < w.diffractedZones.size() ? w.diffractedZones[k] : 0);
        }
    }
    // The caustic: t is the time along the ray from A of each conjugate point, heading that ray's
    // β_A. The cut locus: t the time both extremals reach the point, heading the first one's β_A.
    const TheoryResults& th = doc.theory();
    if (ov.caustic && th.caustic)
        for (std::size_t k = 0; k < th.caustic->branches.size(); ++k)
            for (const CausticPoint& p : th.caustic->branches[k])
                out << "caustic," << k << ',' << num(rad(p.heading)) << ',' << num(p.time) << ',' << num(p.position.x())
                    << ',' << num(p.position.y()) << ',' << num(th.depart + p.time) << ",,\n";
    if (ov.cutLocus && th.cutLocus)
        for (std::size_t k = 0; k < th.cutLocus->branches.size(); ++k)
            for (const CutPoint& p : th.cutLocus->branches[k])
                out << "cut-locus," << k << ',' << num(rad(p.headings[0])) << ',' << num(p.time) << ','
                    << num(p.position.x()) << ',' << num(p.position.y()) << ',' << num(th.depart + p.time) << ",,\n";
    if (ov.baselines) {
        if (fl.pursuit)
            writePath("pursuit", 0, kNaN, fl.pursuit->path, fl.depart, 1.0);
        if (fl.straightTrack)
            writePath("straight", 0, kNaN, fl.straightTrack->path, fl.depart, 1.0);
    }
    out.flush();
    return finish(file, path, bytes, error);
}

bool writeTimeToGoMapCsv(const TimeToGoMap& map, const QString& path, QString* error)
{
    QSaveFile file(path);
    if (!open(file, path, error))
        return false;
    QByteArray bytes;
    QTextStream out(&bytes, QIODevice::WriteOnly);
    const bool withError = !map.error.empty();
    out << (withError ? "x,y,time,error\n" : "x,y,time\n");
    for (int j = 0; j < map.grid.ny; ++j)
        for (int i = 0; i < map.grid.nx; ++i) {
            const Vec2 c = map.grid.cellCentre(i, j);
            out << num(c.x()) << ',' << num(c.y()) << ',' << num(map.at(i, j));
            if (withError)
                out << ',' << num(map.errorAt(i, j));
            out << '\n';
        }
    out.flush();
    return finish(file, path, bytes, error);
}

} // namespace zermelo::model
