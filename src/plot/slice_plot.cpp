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

}  // namespace

std::string PlotSlice(const Scene& scene, const PlotSettings& settings, PlotStats* stats) {
    // Plot axes: z = c shows (x, y); x = c shows (y, z); y = c shows (x, z).
    const int a = settings.axis;
    const int sAxis = a == 0 ? 1 : 0, tAxis = a == 2 ? 1 : 2;
    auto to3 = [&](double s, double t) {
        Vec3 p(0);
        p[a] = settings.offset;
        p[sAxis] = s;
        p[tAxis] = t;
        return p;
    };
    // The chosen primitive C.
    const Primitive* c = nullptr;
    for (const Primitive* p : scene.primitives)
        if (p->Name() == settings.primitive) c = p;
    if (!settings.primitive.empty() && !c)
        throw Error("unknown primitive '" + settings.primitive + "'");
    if (!c)
        for (const Primitive* p : scene.primitives)
            if (!c && !p->GetAttributes().texture.empty()) c = p;
    if (!c) c = scene.primitives.front();
    const auto contexts = BuildPrimitiveContexts(*scene.model);
    const PrimitiveContext* ctx = nullptr;
    for (const PrimitiveContext& k : contexts)
        if (k.primitive == c) ctx = &k;
    const bool plain = ctx && ctx->rootToBlend.empty() && ctx->blendToPrimitive.empty();

    // The frame: the support box on the plane, with a margin.
    const Box box = scene.model->SupportBox();
    double s0 = box.lo[sAxis], s1 = box.hi[sAxis], t0 = box.lo[tAxis], t1 = box.hi[tAxis];
    const double margin = 0.05 * std::max(s1 - s0, t1 - t0);
    s0 -= margin, s1 += margin, t0 -= margin, t1 += margin;
    const double h = std::max(s1 - s0, t1 - t0) / settings.resolution;
    const int nx = static_cast<int>((s1 - s0) / h) + 2, ny = static_cast<int>((t1 - t0) / h) + 2;
    std::vector<std::vector<double>> field(ny, std::vector<double>(nx)),
        support(ny, std::vector<double>(nx));
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            const Vec3 p = to3(s0 + i * h, t0 + j * h);
            field[j][i] = scene.model->Value(p) - scene.iso;
            if (plain) {
                const SkeletonQuery q = c->GetSkeleton().Closest(p);
                support[j][i] = q.supportRadius - q.distance;
            }
        }
    }
    const std::vector<Segment2> iso = Contour(field, s0, t0, h);

    const double width = 800, scale = width / (s1 - s0), height = scale * (t1 - t0);
    auto X = [&](double s) { return (s - s0) * scale; };
    auto Y = [&](double t) { return (t1 - t) * scale; };
    std::ostringstream svg;
    svg.precision(6);
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
        << "\" viewBox=\"0 0 " << width << " " << height << "\">\n";
    svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    auto segments = [&](const std::vector<Segment2>& segs, const char* style) {
        svg << "<path " << style << " fill=\"none\" d=\"";
        for (const Segment2& g : segs)
            svg << "M" << X(g.x0) << " " << Y(g.y0) << "L" << X(g.x1) << " " << Y(g.y1);
        svg << "\"/>\n";
    };
    if (plain)
        segments(Contour(support, s0, t0, h),
                 "stroke=\"#3b6fd8\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"");
    segments(iso, "stroke=\"black\" stroke-width=\"2.5\"");

    // Skeletons (projected onto the plane).
    auto polyline = [&](const std::vector<Vec3>& pts, const char* style) {
        svg << "<polyline " << style << " fill=\"none\" points=\"";
        for (const Vec3& p : pts) svg << X(p[sAxis]) << "," << Y(p[tAxis]) << " ";
        svg << "\"/>\n";
    };
    for (const Primitive* p : scene.primitives) {
        const Skeleton& sk = p->GetSkeleton();
        const char* style =
            p == c ? "stroke=\"#c0392b\" stroke-width=\"3\"" : "stroke=\"#555\" stroke-width=\"2\"";
        const std::vector<Vec3> outline = sk.Outline();
        if (outline.size() == 1) {
            svg << "<circle cx=\"" << X(outline[0][sAxis]) << "\" cy=\"" << Y(outline[0][tAxis])
                << "\" r=\"4\" fill=\"" << (p == c ? "#c0392b" : "#555") << "\"/>\n";
        } else {
            polyline(outline, style);
        }
    }

    // Trajectories from evenly spaced points of the iso contour.
    double total = 0;
    for (const Segment2& g : iso) total += std::hypot(g.x1 - g.x0, g.y1 - g.y0);
    PlotStats st;
    if (ctx && total > 0 && settings.trajectories > 0) {
        const double spacing = total / settings.trajectories;
        double next = 0.5 * spacing, walked = 0;
        for (const Segment2& g : iso) {
            const double len = std::hypot(g.x1 - g.x0, g.y1 - g.y0);
            while (next < walked + len) {
                const double f = (next - walked) / len;
                const Vec3 p = to3(g.x0 + f * (g.x1 - g.x0), g.y0 + f * (g.y1 - g.y0));
                next += spacing;
                std::vector<PrimitiveWeight> w;
                scene.model->AccumulateWeights(p, 1.0, w);
                bool hasC = false;
                for (const PrimitiveWeight& x : w) hasC |= x.primitive == c;
                if (!hasC) continue;
                std::vector<Vec3> path;
                const TrajectoryResult r =
                    TraceToSkeletonSurface(*ctx, p, settings.trajectory, &path);
                ++st.trajectories;
                // Finish straight: radially from the last point out to dist = R.
                if (plain) {
                    const SkeletonQuery q = c->GetSkeleton().Closest(path.back());
                    if (q.distance > 0 && q.supportRadius - q.distance > 1e-9)
                        path.push_back(q.closest +
                                       (q.supportRadius / q.distance) * (path.back() - q.closest));
                }
                st.straight += r.status == TrajectoryStatus::Straight;
                st.fallbacks += r.status == TrajectoryStatus::Fallback;
                polyline(path,
                         r.status == TrajectoryStatus::Fallback
                             ? "stroke=\"#e67e22\" stroke-width=\"1.2\" stroke-dasharray=\"3 2\""
                         : r.status == TrajectoryStatus::Straight
                             ? "stroke=\"#7f8c8d\" stroke-width=\"1\""
                             : "stroke=\"#c0392b\" stroke-width=\"1.2\"");
                svg << "<circle cx=\"" << X(p[sAxis]) << "\" cy=\"" << Y(p[tAxis])
                    << "\" r=\"2\" fill=\"black\"/>\n";
            }
            walked += len;
        }
    }
    svg << "</svg>\n";
    if (stats) *stats = st;
    return svg.str();
}

}  // namespace blobtex
