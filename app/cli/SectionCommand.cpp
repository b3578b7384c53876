#include "app/cli/SectionCommand.h"

#include "app/cli/OptionChecks.h"
#include "app/cli/UsageError.h"
#include <filesystem>
#include <iomanip>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "imaging/ImageLoader.h"
#include "imaging/OverlayRenderer.h"
#include "imaging/SectionAnalyzer.h"

namespace petiolab::app {

namespace {

struct SectionCliOptions {
    std::vector<std::filesystem::path> images;
    std::optional<double> pixelSizeUm;
    std::string bundles = "brighter";
    std::string polarity = "auto";
    std::optional<double> threshold;
    std::optional<double> minBundleAreaUm2;
    std::filesystem::path overlay;
    std::filesystem::path csv;
    bool json = false;
    bool details = false;
    int page = 0;
    double maxMegapixels = imaging::kDefaultMaxImagePixels * 1e-6;
};

// One overlay per image: OUT.png for a single image, OUT_<stem>.png for a batch.
std::filesystem::path overlayPath(const std::filesystem::path& base, const std::filesystem::path& image, bool batch) {
    if (!batch) return base;
    std::filesystem::path p = base;
    p.replace_filename(base.stem().string() + "_" + image.stem().string() + base.extension().string());
    return p;
}

void printHuman(std::ostream& out, const imaging::SectionResult& r) {
    const nlohmann::json j = r;
    const std::string u = j["units"];
    out << r.image << "\n";
    out << "  pixel size: "
        << (r.scaleKnown ? std::to_string(r.scale.dx_m * 1e6) + " µm (" + r.scale.source + ")" : "none (lengths in px)")
        << "\n";
    auto line = [&](const char* name, const char* key, const std::string& unit) {
        if (j[key].is_null()) return;
        out << "  " << std::left << std::setw(22) << name << j[key].get<double>() << " " << unit << "\n";
    };
    line("area", "area_mm2", u + "²");
    line("Iy", "Iy_mm4", u + "⁴");
    line("Iz", "Iz_mm4", u + "⁴");
    line("J", "J_mm4", u + "⁴");
    line("r_eq = sqrt(J/A)", "r_eq_mm", u);
    line("centre-line U", "centreline_mm", u);
    line("wall thickness t", "wall_thickness_mm", u);
    line("K thin (U t³/3)", "K_thin_mm4", u + "⁴");
    line("K Saint-Venant", "K_saint_venant_mm4", u + "⁴");
    line("bundle area ratio", "bundle_area_ratio", "");
    out << "  bundles: " << r.bundles.size() << ", quality: " << r.quality << "\n";
    for (const auto& w : r.warnings) out << "  warning: " << w << "\n";
}

}  // namespace

void addSectionCommand(CLI::App& app, CliContext& ctx) {
    auto o = std::make_shared<SectionCliOptions>();
    auto* cmd = app.add_subcommand("section", "Analyse SEM cross-section images: geometry, bundles, centre-line, torsion constants");
    cmd->add_option("images", o->images, "Image files (TIFF, PNG, JPEG, BMP)")->required();
    cmd->add_option("--pixel-size-um", o->pixelSizeUm, "Pixel size in µm (overrides vendor metadata)")
        ->check(checks::positive());
    cmd->add_option("--bundles", o->bundles, "Vascular bundles are brighter or darker than the parenchyma")
        ->check(CLI::IsMember({"brighter", "darker"}))
        ->capture_default_str();
    cmd->add_option("--polarity", o->polarity, "The section is brighter or darker than its background, or auto")
        ->check(CLI::IsMember({"auto", "brighter", "darker"}))
        ->capture_default_str();
    cmd->add_option("--threshold", o->threshold, "Section threshold in the image's grey levels (default: Otsu)")
        ->check(checks::between(0.0, 65535.0));
    cmd->add_option("--min-bundle-area-um2", o->minBundleAreaUm2, "Smaller bundle candidates are noise (µm²)")
        ->check(checks::nonNegative());
    cmd->add_option("--page", o->page, "TIFF page to analyse (0-based)")->check(checks::integerBetween(0, 65535));
    cmd->add_option("--max-megapixels", o->maxMegapixels,
                    "Refuse larger images, read from their header before decoding (about 20 bytes per pixel)")
        ->check(checks::between(0.01, 1e5))
        ->capture_default_str();
    cmd->add_option("--overlay", o->overlay, "Write an overlay PNG (OUT_<image>.png for several images)");
    cmd->add_option("--csv", o->csv, "Write one CSV row per image");
    cmd->add_flag("--json", o->json, "Print a JSON array, one object per image, on stdout");
    cmd->add_flag("--details", o->details, "With --json: add per-bundle, radial and wall-thickness details");
    cmd->callback([o, &ctx] {
        imaging::SectionAnalyzerOptions opts;
        opts.bundles = o->bundles == "darker" ? imaging::BundlePolarity::Darker : imaging::BundlePolarity::Brighter;
        opts.sectionPolarity = o->polarity == "brighter" ? imaging::Polarity::Brighter
                               : o->polarity == "darker" ? imaging::Polarity::Darker
                                                         : imaging::Polarity::Auto;
        opts.threshold = o->threshold;
        opts.maxImagePixels = static_cast<std::int64_t>(o->maxMegapixels * 1e6);
        if (o->minBundleAreaUm2) {
            if (*o->minBundleAreaUm2 < 0) throw Error("--min-bundle-area-um2 must not be negative");
            opts.minBundleArea_um2 = *o->minBundleAreaUm2;
        }
        std::optional<imaging::PixelScale> user;
        if (o->pixelSizeUm) user = imaging::PixelScale::fromMicrometres(*o->pixelSizeUm);  // throws when absurd
        const imaging::SectionAnalyzer analyzer(opts);

        nlohmann::json all = nlohmann::json::array();
        std::string csv = imaging::csvHeader();
        int failed = 0;
        const size_t n = o->images.size();
        for (size_t i = 0; i < n; ++i) {
            const auto& path = o->images[i];
            ctx.feedback.throwIfCancelled();
            ctx.feedback.setLabel(path.filename().string() + " (" + std::to_string(i + 1) + "/" + std::to_string(n) + ")");
            SubFeedback sub(ctx.feedback, static_cast<double>(i) / n, static_cast<double>(i + 1) / n);
            try {
                imaging::SectionResult r = analyzer.analyzeFile(path, user, sub, o->page);
                if (!o->overlay.empty())
                    imaging::OverlayRenderer::writePng(overlayPath(o->overlay, path, n > 1),
                                                       imaging::loadImage(path, o->page, opts.maxImagePixels).grey, r);
                nlohmann::json j = r;
                if (o->details) j["details"] = imaging::detailsToJson(r);
                all.push_back(j);
                csv += imaging::csvRow(r);
                if (!o->json) printHuman(ctx.out, r);
            } catch (const CancelledError&) {
                throw;
            } catch (const Error& e) {
                ++failed;
                ctx.feedback.warning(std::string("skipped: ") + e.what());
                all.push_back({{"image", path.string()}, {"error", e.message()}});
            }
        }
        ctx.feedback.setProgress(1.0);
        if (!o->csv.empty()) writeFileAtomically(o->csv, csv);
        if (o->json) ctx.out << all.dump(2) << "\n";
        if (failed > 0)
            throw Error(std::to_string(failed) + " of " + std::to_string(n) + " image(s) could not be analysed");
    });
}

}  // namespace petiolab::app
