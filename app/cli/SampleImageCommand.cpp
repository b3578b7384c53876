#include "app/cli/SampleImageCommand.h"

#include "app/cli/OptionChecks.h"
#include "app/cli/UsageError.h"
#include "core/Excerpt.h"
#include <filesystem>
#include <memory>
#include <ostream>

#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "imaging/SyntheticSectionGenerator.h"

namespace petiolab::app {

namespace {

struct SampleImageCliOptions {
    std::filesystem::path out;
    std::string part = "middle";
    std::string size = "1280x960";
    std::uint64_t seed = 1;
    int bitDepth = 8;
    double pixelSizeUm = 0.0;
    double rotationDeg = 0.0;
    double bundleRatio = -1.0;
    bool noDataBar = false;
    bool json = false;
};

cv::Size parseSize(const std::string& text) {
    const auto x = text.find('x');
    try {
        if (x != std::string::npos) {
            size_t a = 0, b = 0;
            const int w = std::stoi(text.substr(0, x), &a);
            const int h = std::stoi(text.substr(x + 1), &b);
            if (a == x && b == text.size() - x - 1) {
                // The generator draws every pixel several times: a size beyond
                // 16k per side would be a typo and minutes of work.
                if (w < 64 || h < 64 || w > 16384 || h > 16384)
                    throw UsageError("--size: each side must lie in [64, 16384] px, got " + std::to_string(w) + "x" +
                                     std::to_string(h));
                return {w, h};
            }
        }
    } catch (const UsageError&) {
        throw;
    } catch (...) {
    }
    throw UsageError("--size must look like 1280x960, got " + quotedExcerpt(text));
}

}  // namespace

void addSampleImageCommand(CLI::App& app, CliContext& ctx) {
    auto o = std::make_shared<SampleImageCliOptions>();
    auto* cmd = app.add_subcommand("sample-image", "Write a synthetic SEM petiole cross-section with its Hitachi sidecar and ground truth");
    cmd->add_option("out", o->out, "Image to write (.tif, .png, ...)")->required();
    cmd->add_option("--part", o->part, "Petiole part: sets the bundle ratio of the study's Table 1")
        ->check(CLI::IsMember({"tip", "middle", "end"}))
        ->capture_default_str();
    cmd->add_option("--size", o->size, "Image size WxH in pixels")->capture_default_str();
    cmd->add_option("--seed", o->seed, "Random seed; the same seed gives the same image")->capture_default_str();
    cmd->add_option("--bit-depth", o->bitDepth, "8 or 16")->check(CLI::IsMember({8, 16}))->capture_default_str();
    cmd->add_option("--pixel-size-um", o->pixelSizeUm, "Pixel size in µm (default: the section fills the frame)")
        ->check(checks::positive());
    cmd->add_option("--rotation-deg", o->rotationDeg, "Rotation of the section, counter-clockwise")
        ->check(checks::between(-3600.0, 3600.0));
    cmd->add_option("--bundle-ratio", o->bundleRatio, "Bundle area ratio to draw (default: the part's)")
        ->check(checks::between(0.0, 0.9));
    cmd->add_flag("--no-data-bar", o->noDataBar, "Leave out the SEM data bar");
    cmd->add_flag("--json", o->json, "Print the ground truth as JSON on stdout");
    cmd->callback([o, &ctx] {
        imaging::SyntheticSectionOptions s;
        s.part = imaging::parsePetiolePart(o->part);
        s.size = parseSize(o->size);
        s.seed = o->seed;
        s.bitDepth = o->bitDepth;
        s.pixelSize_um = o->pixelSizeUm;
        s.rotation_deg = o->rotationDeg;
        s.bundleRatio = o->bundleRatio;
        s.dataBar = !o->noDataBar;
        ctx.feedback.setLabel("drawing " + o->part + " section");
        ctx.feedback.setProgress(0.0);
        auto section = imaging::SyntheticSectionGenerator::generate(s);
        imaging::SyntheticSectionGenerator::write(section, o->out);
        ctx.feedback.setProgress(1.0);
        nlohmann::json j = section.truth;
        j["image"] = o->out.string();
        j["part"] = o->part;
        if (o->json) ctx.out << j.dump(2) << "\n";
        else
            ctx.out << "wrote " << o->out.string() << " (+ sidecar .txt, ground truth .truth.json): " << o->part
                    << ", bundle ratio " << section.truth.bundleAreaRatio << ", pixel " << section.truth.pixelSize_um
                    << " µm\n";
    });
}

}  // namespace petiolab::app
