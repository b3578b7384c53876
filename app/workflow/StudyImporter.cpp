#include "app/workflow/StudyImporter.h"

#include <map>
#include <set>
#include <utility>
#include <vector>

#include "core/AtomicFile.h"
#include "core/CurveCsv.h"
#include "core/Error.h"
#include "core/Excerpt.h"
#include "core/StudyIO.h"
#include "core/TestKindTraits.h"
#include "core/TextTable.h"
#include "core/Units.h"

namespace petiolab::app {

namespace fs = std::filesystem;

namespace {

const std::set<std::string> kKnownColumns = {"id",    "part",       "moisture_group", "moisture_pct",
                                             "direction", "length_mm", "span_mm",        "grip_mm", "test",
                                             "speed", "speed_unit", "curve_file",     "image_file"};

struct RowReader {
    const TextTable& table;
    std::size_t row;

    std::string text(const std::string& name) const {
        const auto c = table.column(name);
        return c ? table.rows[row][*c] : std::string();
    }
    std::optional<double> number(const std::string& name) const {
        const auto c = table.column(name);
        if (!c || table.rows[row][*c].empty()) return std::nullopt;
        return table.number(row, *c);
    }
    [[noreturn]] void fail(const std::string& name, const std::string& what) const {
        const auto c = table.column(name);
        throw Error(what, table.file, table.lineOfRow[row], c ? static_cast<int>(*c + 1) : 0);
    }
};

// The files an import copies into the study. They are copied only once every
// row has been read and checked, so a refused table leaves no half-filled
// study folder; two sources of the same name get distinct names.
class PendingCopies {
public:
    // Returns the path the copy will have, relative to the study.
    std::string add(const fs::path& source, const std::string& sub) {
        const fs::path canonical = fs::weakly_canonical(source);
        if (auto it = bySource_.find(canonical.string() + "\n" + sub); it != bySource_.end()) return it->second;
        std::string rel = (fs::path(sub) / source.filename()).generic_string();
        for (int n = 2; taken_.count(rel); ++n)
            rel = (fs::path(sub) / (source.stem().string() + "-" + std::to_string(n) + source.extension().string()))
                      .generic_string();
        taken_.insert(rel);
        bySource_[canonical.string() + "\n" + sub] = rel;
        copies_.emplace_back(source, rel);
        return rel;
    }
    // A companion (a vendor sidecar) that must keep its image's stem.
    void addBeside(const fs::path& source, const std::string& imageRel) {
        fs::path rel = fs::path(imageRel);
        rel.replace_extension(source.extension());
        copies_.emplace_back(source, rel.generic_string());
    }
    void run(const fs::path& studyFolder) const {
        for (const auto& [source, rel] : copies_) writeFileAtomically(studyFolder / rel, readFile(source));
    }

private:
    std::map<std::string, std::string> bySource_;
    std::set<std::string> taken_;
    std::vector<std::pair<fs::path, std::string>> copies_;
};

}  // namespace

StudyImportResult importStudyTable(const StudyImportOptions& options) {
    const TextTable table = readTextTable(options.table);
    if (!table.column("id")) throw Error("missing required column 'id'", table.file, 1);
    if (!table.column("test")) throw Error("missing required column 'test'", table.file, 1);
    if (table.rows.empty()) throw Error("no rows after the header", table.file);
    if (fs::exists(options.outFolder / "study.json") && !options.overwrite)
        throw Error("a study already exists here; choose another folder (nothing was changed)",
                    (options.outFolder / "study.json").string());

    const fs::path base = options.table.has_parent_path() ? options.table.parent_path() : fs::path(".");
    StudyImportResult result;
    Study& study = result.study;
    study.folder = options.outFolder;
    study.title = options.title.empty() ? options.table.stem().string() : options.title;

    PendingCopies copies;
    std::map<std::string, std::size_t> specimenIndex;
    std::map<std::string, int> testsPerSpecimen;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        const RowReader row{table, r};
        Specimen sp;
        sp.id = row.text("id");
        if (sp.id.empty()) row.fail("id", "empty specimen id");
        sp.part = row.text("part");
        sp.moistureGroup = row.text("moisture_group");
        sp.moisturePct = row.number("moisture_pct");
        if (sp.moisturePct && (*sp.moisturePct < 0 || *sp.moisturePct > 100))
            row.fail("moisture_pct", "moisture content must lie in 0–100 %");
        try {
            sp.direction = parseTwistDirection(row.text("direction"));
        } catch (const Error& e) {
            row.fail("direction", e.message());
        }
        if (auto mm = row.number("length_mm")) {
            if (*mm <= 0) row.fail("length_mm", "length must be positive");
            sp.length_m = *mm * 1e-3;
        }
        for (std::size_t c = 0; c < table.header.size(); ++c) {
            if (kKnownColumns.count(table.header[c]) || table.rows[r][c].empty()) continue;
            sp.notes += (sp.notes.empty() ? "" : "; ") + table.header[c] + "=" + table.rows[r][c];
        }

        TestRecord test;
        try {
            test.kind = parseTestKind(row.text("test"));
        } catch (const Error& e) {
            row.fail("test", e.message());
        }
        // The same specimen appears once per test; the rows must agree on it.
        if (auto it = specimenIndex.find(sp.id); it != specimenIndex.end()) {
            Specimen& known = study.specimens[it->second];
            if (known.part != sp.part || known.moistureGroup != sp.moistureGroup)
                row.fail("part", "specimen '" + excerpt(sp.id) + "' appears with a different part or moisture group than before");
            if (known.direction == TwistDirection::None) known.direction = sp.direction;
        } else {
            specimenIndex[sp.id] = study.specimens.size();
            study.specimens.push_back(sp);
        }
        const int n = ++testsPerSpecimen[sp.id];
        test.specimenId = sp.id;
        test.id = sp.id + "-" + toString(test.kind) + (n > 1 ? "-" + std::to_string(n) : "");
        if (auto span = row.number("span_mm")) test.span_m = *span * 1e-3;
        if (auto grip = row.number("grip_mm")) {
            if (!(*grip > 0.0)) row.fail("grip_mm", "expected a positive length (mm) held in each grip");
            test.grip_m = *grip * 1e-3;
        }
        if (auto speed = row.number("speed")) {
            const std::string unitText = row.text("speed_unit");
            if (unitText.empty()) row.fail("speed_unit", "speed given without speed_unit (e.g. mm/s, °/min)");
            const auto unit = tryParseUnit(unitText);
            if (!unit) row.fail("speed_unit", "unknown unit '" + excerpt(unitText) + "'");
            const Dimension expected = traitsOf(test.kind).angular ? Dimension::AngularVelocity : Dimension::Velocity;
            if (unit->dimension != expected)
                row.fail("speed_unit", "'" + excerpt(unitText) + "' is not a unit of " + dimensionName(expected) + " for a " +
                                           toString(test.kind) + " test");
            test.rateSi = unit->toSi(*speed);
        }
        const std::string curveFile = row.text("curve_file");
        if (!curveFile.empty()) {
            const fs::path source = base / curveFile;
            if (!fs::exists(source)) row.fail("curve_file", "curve file not found: " + source.string());
            test.curve = readCurveCsv(source, test.kind);  // validate before copying
            test.curveFile = copies.add(source, "curves");
        } else {
            result.warnings.push_back(test.id + ": no curve file");
        }
        const std::string imageFile = row.text("image_file");
        if (!imageFile.empty()) {
            const fs::path source = base / imageFile;
            if (!fs::exists(source)) row.fail("image_file", "image file not found: " + source.string());
            bool known = false;
            for (const auto& im : study.images) known = known || (im.specimenId == sp.id && fs::path(im.file).filename() == source.filename());
            if (!known) {
                ImageRecord image;
                image.id = sp.id + "-image" + (study.images.empty() ? "" : "-" + std::to_string(study.images.size() + 1));
                image.specimenId = sp.id;
                image.file = copies.add(source, "images");
                // Vendor sidecars travel with their image (Hitachi .txt).
                for (const char* ext : {".txt", ".TXT"}) {
                    fs::path sidecar = source;
                    sidecar.replace_extension(ext);
                    if (fs::is_regular_file(sidecar)) copies.addBeside(sidecar, image.file);
                }
                study.images.push_back(image);
            }
        }
        // A torsion test without the specimen length gives no modulus; the
        // import used to accept it and leave `study check` to find the errors.
        if (traitsOf(test.kind).angular && !study.specimens[specimenIndex[sp.id]].length_m && !sp.length_m) {
            if (!table.column("length_mm"))
                throw Error("missing column 'length_mm': torsion tests need the specimen length (mm) for the "
                            "modulus G = L b / K (nothing was imported)",
                            table.file, 1);
            row.fail("length_mm", "torsion test of specimen '" + excerpt(sp.id) + "' without length_mm (nothing was imported)");
        }
        if (sp.length_m && !study.specimens[specimenIndex[sp.id]].length_m)
            study.specimens[specimenIndex[sp.id]].length_m = sp.length_m;
        study.tests.push_back(std::move(test));
    }
    copies.run(study.folder);
    saveStudy(study);
    return result;
}

}  // namespace petiolab::app
