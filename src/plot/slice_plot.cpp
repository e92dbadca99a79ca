#include "blobtex/plot/slice_plot.h"

#include <cmath>
#include <functional>
#include <sstream>

namespace blobtex {

namespace {

struct Segment2 {
    double x0, y0, x1, y1;
};

// Marching squares for g = 0 on a grid of values g[j][i] at (x0 + i h, y0 + j h).
std::vector<Segment2> Contour(const std::vector<std::vector<double>>& g, double x0, double y0,
                              double h) {
    std::vector<Segment2> out;
    const size_t ny = g.size(), nx = g[0].size();
    auto lerp = [](double a, double b) { return a / (a - b); };
    for (size_t j = 0; j + 1 < ny; ++j) {
        for (size_t i = 0; i + 1 < nx; ++i) {
            const double v[4] = {g[j][i], g[j][i + 1], g[j + 1][i + 1],
                                 g[j + 1][i]};  // ccw from (i, j)
            const double px[4] = {0, 1, 1, 0}, py[4] = {0, 0, 1, 1};
            std::vector<std::pair<double, double>> cross;
            for (int e = 0; e < 4; ++e) {
                const int a = e, b = (e + 1) % 4;
                if ((v[a] >= 0) != (v[b] >= 0)) {
                    const double t = lerp(v[a], v[b]);
                    cross.emplace_back(px[a] + t * (px[b] - px[a]), py[a] + t * (py[b] - py[a]));
                }
            }
            auto emit = [&](size_t a, size_t b) {
                out.push_back({x0 + (i + cross[a].first) * h, y0 + (j + cross[a].second) * h,
                               x0 + (i + cross[b].first) * h, y0 + (j + cross[b].second) * h});
            };
            if (cross.size() == 2) {
                emit(0, 1);
            } else if (cross.size() == 4) {  // saddle: decide by the centre value
                const double centre = 0.25 * (v[0] + v[1] + v[2] + v[3]);
                if ((centre >= 0) == (v[0] >= 0)) {
                    emit(0, 3);
                    emit(1, 2);
                } else {
                    emit(0, 1);
                    emit(2, 3);
                }
            }
        }
    }
    return out;
}

// The primitive C of the plot: the named one, else the first textured one, else the first.
const Primitive& ChoosePrimitive(const Scene& scene, const std::string& name) {
    const Primitive* c = nullptr;
    for (const Primitive* p : scene.primitives)
        if (p->Name() == name) c = p;
    if (!name.empty() && !c) throw Error("unknown primitive '" + name + "'");
    if (!c)
        for (const Primitive* p : scene.primitives)
            if (!c && !p->GetAttributes().texture.empty()) c = p;
    return c ? *c : *scene.primitives.front();
}

// One plot: the plane's frame, the grids sampled on it and the SVG written from them.
class SlicePlotter {
  public:
    SlicePlotter(const Scene& scene, const PlotSettings& settings)
        : scene_(scene),
          settings_(settings),
          sAxis_(settings.axis == 0 ? 1 : 0),  // z = c shows (x, y); x = c: (y, z); y = c: (x, z)
          tAxis_(settings.axis == 2 ? 1 : 2),
          c_(ChoosePrimitive(scene, settings.primitive)),
          contexts_(BuildPrimitiveContexts(*scene.model)) {
        for (const PrimitiveContext& k : contexts_)
            if (k.primitive == &c_) ctx_ = &k;
        plain_ = ctx_ && ctx_->rootToBlend.empty() && ctx_->blendToPrimitive.empty();
        // The frame: the support box on the plane, with a margin.
        const Box box = scene.model->SupportBox();
        s0_ = box.lo[sAxis_], s1_ = box.hi[sAxis_], t0_ = box.lo[tAxis_], t1_ = box.hi[tAxis_];
        const double margin = 0.05 * std::max(s1_ - s0_, t1_ - t0_);
        s0_ -= margin, s1_ += margin, t0_ -= margin, t1_ += margin;
        h_ = std::max(s1_ - s0_, t1_ - t0_) / settings.resolution;
        scale_ = Width / (s1_ - s0_);
    }

    std::string Write(PlotStats* stats) {
        WriteContours();
        WriteSkeletons();
        const PlotStats st = WriteTrajectories();
        svg_ << "</g>\n";
        WriteAxes();
        WriteLegend();
        svg_ << "</svg>\n";
        if (stats) *stats = st;
        return svg_.str();
    }

  private:
    // The plot's own area, and the margins around it for the axes and the legend.
    static constexpr double Width = 800, Left = 56, Top = 16, Bottom = 44, LegendWidth = 250;

    // A round step for about `count` ticks over `range`: 1, 2 or 5 times a power of ten.
    static double TickStep(double range, int count) {
        const double raw = range / count, power = std::pow(10, std::floor(std::log10(raw)));
        for (double m : {1.0, 2.0, 5.0})
            if (m * power >= raw) return m * power;
        return 10 * power;
    }
    static const char* AxisName(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

    // Ticks and labels in scene units along the bottom (s) and left (t) edges, the axis names,
    // and a scale bar of one tick step.
    void WriteAxes() {
        const double height = scale_ * (t1_ - t0_);
        svg_ << "<g font-family=\"sans-serif\" font-size=\"12\" fill=\"#333\" stroke=\"#333\">\n";
        svg_ << "<rect x=\"" << Left << "\" y=\"" << Top << "\" width=\"" << Width << "\" height=\""
             << height << "\" fill=\"none\" stroke-width=\"1\"/>\n";
        const double step = TickStep(std::max(s1_ - s0_, t1_ - t0_), 8);
        for (double s = std::ceil(s0_ / step) * step; s <= s1_; s += step) {
            const double x = Left + X(s);
            svg_ << "<line x1=\"" << x << "\" y1=\"" << Top + height << "\" x2=\"" << x
                 << "\" y2=\"" << Top + height + 5 << "\"/>\n";
            svg_ << "<text x=\"" << x << "\" y=\"" << Top + height + 18
                 << "\" stroke=\"none\" text-anchor=\"middle\">" << (std::abs(s) < 1e-12 ? 0 : s)
                 << "</text>\n";
        }
        for (double t = std::ceil(t0_ / step) * step; t <= t1_; t += step) {
            const double y = Top + Y(t);
            svg_ << "<line x1=\"" << Left - 5 << "\" y1=\"" << y << "\" x2=\"" << Left << "\" y2=\""
                 << y << "\"/>\n";
            svg_ << "<text x=\"" << Left - 8 << "\" y=\"" << y + 4
                 << "\" stroke=\"none\" text-anchor=\"end\">" << (std::abs(t) < 1e-12 ? 0 : t)
                 << "</text>\n";
        }
        svg_ << "<text x=\"" << Left + Width / 2 << "\" y=\"" << Top + height + 36
             << "\" stroke=\"none\" text-anchor=\"middle\">" << AxisName(sAxis_) << "</text>\n";
        svg_ << "<text x=\"" << 14 << "\" y=\"" << Top + height / 2
             << "\" stroke=\"none\" text-anchor=\"middle\">" << AxisName(tAxis_) << "</text>\n";
        // The scale bar, inside the plot's lower right corner.
        const double bar = step * scale_, bx = Left + Width - 16 - bar, by = Top + height - 16;
        svg_ << "<line x1=\"" << bx << "\" y1=\"" << by << "\" x2=\"" << bx + bar << "\" y2=\""
             << by << "\" stroke-width=\"3\"/>\n";
        svg_ << "<text x=\"" << bx + bar / 2 << "\" y=\"" << by - 6
             << "\" stroke=\"none\" text-anchor=\"middle\">" << step << " unit"
             << (step == 1 ? "" : "s") << "</text>\n";
        svg_ << "</g>\n";
    }

    // What each mark means, beside the plot.
    void WriteLegend() {
        const double x = Left + Width + 16;
        double y = Top + 14;
        svg_ << "<g font-family=\"sans-serif\" font-size=\"12\" fill=\"#333\">\n";
        svg_ << "<text x=\"" << x << "\" y=\"" << y << "\" font-weight=\"bold\">"
             << AxisName(settings_.axis) << " = " << settings_.offset << "; C = " << c_.Name()
             << "</text>\n";
        y += 22;
        const auto entry = [&](const char* style, const char* label, bool dot = false) {
            if (dot) {
                svg_ << "<circle cx=\"" << x + 14 << "\" cy=\"" << y - 4 << "\" r=\"3.5\" " << style
                     << "/>\n";
            } else {
                svg_ << "<line x1=\"" << x << "\" y1=\"" << y - 4 << "\" x2=\"" << x + 28
                     << "\" y2=\"" << y - 4 << "\" " << style << "/>\n";
            }
            svg_ << "<text x=\"" << x + 36 << "\" y=\"" << y << "\">" << label << "</text>\n";
            y += 20;
        };
        entry("stroke=\"black\" stroke-width=\"2.5\"", "the surface F = T");
        if (plain_) entry(SupportStyle, "C's support boundary (L = 0)");
        entry("fill=\"#c0392b\"", "C's skeleton", true);
        entry("fill=\"#555\"", "other skeletons", true);
        entry(BentStyle, "eq. 7 trajectory, bent by blends");
        entry(StraightStyle, "straight (C alone: closed form)");
        entry(FallbackStyle, "fallback (radial)");
        entry("fill=\"black\"", "the trajectory's surface point", true);
        svg_ << "</g>\n";
    }

    // (Solid: the contour is a path of cell-sized pieces, on which dashes would restart.)
    static constexpr const char* SupportStyle = "stroke=\"#3b6fd8\" stroke-width=\"1.2\"";
    static constexpr const char* BentStyle = "stroke=\"#c0392b\" stroke-width=\"1.2\"";
    // Light: straight paths are most of them, and drawn dark they hatched the region solid.
    static constexpr const char* StraightStyle = "stroke=\"#b8bec4\" stroke-width=\"0.7\"";
    static constexpr const char* FallbackStyle =
        "stroke=\"#e67e22\" stroke-width=\"1.2\" stroke-dasharray=\"3 2\"";

    Vec3 To3(double s, double t) const {
        Vec3 p(0);
        p[settings_.axis] = settings_.offset;
        p[sAxis_] = s;
        p[tAxis_] = t;
        return p;
    }
    double X(double s) const { return (s - s0_) * scale_; }
    double Y(double t) const { return (t1_ - t) * scale_; }
    void Path(const std::vector<Segment2>& segs, const char* style) {
        svg_ << "<path " << style << " fill=\"none\" d=\"";
        for (const Segment2& g : segs)
            svg_ << "M" << X(g.x0) << " " << Y(g.y0) << "L" << X(g.x1) << " " << Y(g.y1);
        svg_ << "\"/>\n";
    }
    void Polyline(const std::vector<Vec3>& pts, const char* style) {
        svg_ << "<polyline " << style << " fill=\"none\" points=\"";
        for (const Vec3& p : pts) svg_ << X(p[sAxis_]) << "," << Y(p[tAxis_]) << " ";
        svg_ << "\"/>\n";
    }
    void Dot(const Vec3& p, double r, const char* fill) {
        svg_ << "<circle cx=\"" << X(p[sAxis_]) << "\" cy=\"" << Y(p[tAxis_]) << "\" r=\"" << r
             << "\" fill=\"" << fill << "\"/>\n";
    }

    // The iso contour F = T and, where C's context is plain, C's L = 0 boundary.
    void WriteContours() {
        const int nx = static_cast<int>((s1_ - s0_) / h_) + 2;
        const int ny = static_cast<int>((t1_ - t0_) / h_) + 2;
        std::vector<std::vector<double>> field(ny, std::vector<double>(nx)),
            support(ny, std::vector<double>(nx));
        for (int j = 0; j < ny; ++j) {
            for (int i = 0; i < nx; ++i) {
                const Vec3 p = To3(s0_ + i * h_, t0_ + j * h_);
                field[j][i] = scene_.model->Value(p) - scene_.iso;
                if (plain_) {
                    const SkeletonQuery q = c_.GetSkeleton().Closest(p);
                    support[j][i] = q.supportRadius - q.distance;
                }
            }
        }
        iso_ = Contour(field, s0_, t0_, h_);
        const double height = scale_ * (t1_ - t0_);
        svg_.precision(6);
        const double totalWidth = Left + Width + LegendWidth, totalHeight = Top + height + Bottom;
        svg_ << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << totalWidth << "\" height=\""
             << totalHeight << "\" viewBox=\"0 0 " << totalWidth << " " << totalHeight << "\">\n";
        svg_ << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
        svg_ << "<g transform=\"translate(" << Left << " " << Top << ")\">\n";
        if (plain_) Path(Contour(support, s0_, t0_, h_), SupportStyle);
        Path(iso_, "stroke=\"black\" stroke-width=\"2.5\"");
    }

    // Skeletons, projected onto the plane; C's in red.
    void WriteSkeletons() {
        for (const Primitive* p : scene_.primitives) {
            const std::vector<Vec3> outline = p->GetSkeleton().Outline();
            if (outline.size() == 1) {
                Dot(outline[0], 4, p == &c_ ? "#c0392b" : "#555");
            } else {
                Polyline(outline, p == &c_ ? "stroke=\"#c0392b\" stroke-width=\"3\""
                                           : "stroke=\"#555\" stroke-width=\"2\"");
            }
        }
    }

    // Trajectories from evenly spaced points of the iso contour where C contributes.
    PlotStats WriteTrajectories() {
        PlotStats st;
        double total = 0;
        for (const Segment2& g : iso_) total += std::hypot(g.x1 - g.x0, g.y1 - g.y0);
        if (!ctx_ || !(total > 0) || settings_.trajectories <= 0) return st;
        const double spacing = total / settings_.trajectories;
        double next = 0.5 * spacing, walked = 0;
        for (const Segment2& g : iso_) {
            const double len = std::hypot(g.x1 - g.x0, g.y1 - g.y0);
            for (; next < walked + len; next += spacing) {
                const double f = (next - walked) / len;
                WriteTrajectory(To3(g.x0 + f * (g.x1 - g.x0), g.y0 + f * (g.y1 - g.y0)), st);
            }
            walked += len;
        }
        return st;
    }

    void WriteTrajectory(const Vec3& p, PlotStats& st) {
        std::vector<PrimitiveWeight> w;
        scene_.model->AccumulateWeights(p, 1.0, w);
        bool hasC = false;
        for (const PrimitiveWeight& x : w) hasC |= x.primitive == &c_;
        if (!hasC) return;
        std::vector<Vec3> path;
        const TrajectoryResult r = TraceToSkeletonSurface(*ctx_, p, settings_.trajectory, &path);
        ++st.trajectories;
        // Finish straight: radially from the last point out to dist = R.
        if (plain_) {
            const SkeletonQuery q = c_.GetSkeleton().Closest(path.back());
            if (q.distance > 0 && q.supportRadius - q.distance > 1e-9)
                path.push_back(OntoSupportBoundary(q, path.back()));
        }
        st.straight += r.status == TrajectoryStatus::Straight;
        st.fallbacks += r.status == TrajectoryStatus::Fallback;
        Polyline(path, r.status == TrajectoryStatus::Fallback   ? FallbackStyle
                       : r.status == TrajectoryStatus::Straight ? StraightStyle
                                                                : BentStyle);
        Dot(p, 1.5, "black");
    }

    const Scene& scene_;
    const PlotSettings& settings_;
    const int sAxis_, tAxis_;
    const Primitive& c_;
    const std::vector<PrimitiveContext> contexts_;
    const PrimitiveContext* ctx_ = nullptr;
    bool plain_ = false;
    double s0_, s1_, t0_, t1_, h_, scale_;
    std::vector<Segment2> iso_;
    std::ostringstream svg_;
};

}  // namespace

std::string PlotSlice(const Scene& scene, const PlotSettings& settings, PlotStats* stats) {
    return SlicePlotter(scene, settings).Write(stats);
}

}  // namespace blobtex
