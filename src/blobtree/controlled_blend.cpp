#include "blobtex/blobtree/controlled_blend.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>

#include "blobtex/blobtree/eq3_shares.h"
#include "blobtex/blobtree/primitive.h"
#include "blobtex/core/error.h"

namespace blobtex {

namespace {
// Bron–Kerbosch with pivoting over a small dense adjacency matrix.
void MaximalCliques(const std::vector<std::vector<bool>>& adj, std::vector<size_t> r,
                    std::vector<size_t> p, std::vector<size_t> x,
                    std::vector<std::vector<size_t>>& out) {
    if (p.empty() && x.empty()) {
        std::sort(r.begin(), r.end());
        out.push_back(r);
        return;
    }
    const size_t pivot = !p.empty() ? p.front() : x.front();
    const std::vector<size_t> candidates = p;
    for (size_t v : candidates) {
        if (adj[pivot][v]) continue;
        std::vector<size_t> r2 = r, p2, x2;
        r2.push_back(v);
        for (size_t u : p)
            if (adj[v][u]) p2.push_back(u);
        for (size_t u : x)
            if (adj[v][u]) x2.push_back(u);
        MaximalCliques(adj, r2, p2, x2, out);
        p.erase(std::find(p.begin(), p.end(), v));
        x.push_back(v);
    }
}
}  // namespace

ControlledBlend::ControlledBlend(std::vector<std::unique_ptr<Node>> children,
                                 const std::vector<std::pair<size_t, size_t>>& edges)
    : CompositeNode("controlled", NodeRole::Blend, std::move(children)), edges_(edges) {
    const size_t n = children_.size();
    BLOBTEX_CHECK(n <= MaxChildren);  // the clique search is exponential in the worst case
    std::vector<std::vector<bool>> adj(n, std::vector<bool>(n, false));
    for (auto [a, b] : edges) {
        BLOBTEX_CHECK(a < n && b < n && a != b);
        adj[a][b] = adj[b][a] = true;
    }
    std::vector<size_t> all(n);
    for (size_t i = 0; i < n; ++i) all[i] = i;
    MaximalCliques(adj, {}, all, {}, cliques_);
    std::sort(cliques_.begin(), cliques_.end());
    for (const auto& c : children_)
        zeroOutside_.push_back(c->VanishesOutsideSupport()
                                   ? c->SupportBox()
                                   : Box::Around(Vec3(0), std::numeric_limits<double>::infinity()));
}

double ControlledBlend::ChildValue(size_t i, const Vec3& p) const noexcept {
    return zeroOutside_[i].Contains(p) ? children_[i]->Value(p) : 0.0;
}

size_t ControlledBlend::ActiveClique(const double* values) const noexcept {
    size_t best = 0;
    double bestSum = -1e300;
    for (size_t k = 0; k < cliques_.size(); ++k) {
        double sum = 0;
        for (size_t i : cliques_[k]) sum += values[i];
        if (sum > bestSum) {
            bestSum = sum;
            best = k;
        }
    }
    return best;
}

// The children's values live on the stack (at most MaxChildren): these run once per field
// evaluation, and a heap allocation each time cost more than the clique search.
double ControlledBlend::Value(const Vec3& p) const noexcept {
    std::array<double, MaxChildren> v;
    for (size_t i = 0; i < children_.size(); ++i) v[i] = ChildValue(i, p);
    double sum = 0;
    for (size_t i : cliques_[ActiveClique(v.data())]) sum += v[i];
    return sum;
}

FieldSample ControlledBlend::Sample(const Vec3& p) const noexcept {
    std::array<FieldSample, MaxChildren> s;
    std::array<double, MaxChildren> v;
    for (size_t i = 0; i < children_.size(); ++i) {
        s[i] = zeroOutside_[i].Contains(p) ? children_[i]->Sample(p) : FieldSample{};
        v[i] = s[i].value;
    }
    FieldSample out;
    for (size_t i : cliques_[ActiveClique(v.data())]) {
        out.value += s[i].value;
        out.gradient += s[i].gradient;
    }
    return out;
}

void ControlledBlend::AccumulateWeights(const Vec3& p, double scale,
                                        std::vector<PrimitiveWeight>& out) const {
    std::array<double, MaxChildren> v;
    for (size_t i = 0; i < children_.size(); ++i) v[i] = ChildValue(i, p);
    const std::vector<size_t>& clique = cliques_[ActiveClique(v.data())];
    std::array<double, MaxChildren> inClique;
    for (size_t k = 0; k < clique.size(); ++k) inClique[k] = v[clique[k]];
    GiveEq3Shares(inClique.data(), clique.size(), scale, [&](size_t k, double share) {
        children_[clique[k]]->AccumulateWeights(p, share, out);
    });
}

// F is the largest clique sum: so are its bounds.
template <class ChildBound>
RegionBound ControlledBlend::Combine(const ChildBound& childBound) const noexcept {
    std::array<RegionBound, MaxChildren> b;  // at most MaxChildren: on the stack
    for (size_t i = 0; i < children_.size(); ++i) b[i] = childBound(*children_[i]);
    RegionBound best{Interval{-1e300, -1e300}, 0};
    for (const auto& clique : cliques_) {
        RegionBound sum{Interval(0), 0};
        for (size_t i : clique) {
            sum.value += b[i].value;
            sum.lipschitz += b[i].lipschitz;
        }
        best.value = Max(best.value, sum.value);
        best.lipschitz = std::max(best.lipschitz, sum.lipschitz);
    }
    return best;
}

RegionBound ControlledBlend::Bound(const Ball& region) const noexcept {
    return Combine([&](const Node& c) { return c.Bound(region); });
}

// Along a segment the children's own segment bounds are tighter than those over its ball.
RegionBound ControlledBlend::BoundAlong(const Vec3& a, const Vec3& b) const noexcept {
    return Combine([&](const Node& c) { return c.BoundAlong(a, b); });
}

RegionBound ControlledBlend::BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept {
    return Combine([&](const Node& c) { return c.BoundNear(a, b, radius); });
}

namespace {

// An edge end: the name of a primitive that is a direct child, or a child's index.
size_t EdgeEnd(const NodeArgs& a, size_t element,
               const std::vector<std::unique_ptr<Node>>& children) {
    const std::string& end = a.Names("edges")[element];
    for (size_t i = 0; i < children.size(); ++i) {
        const Primitive* p = children[i]->AsPrimitive();
        if (p && p->Name() == end) return i;
    }
    size_t index = 0;
    const auto [rest, error] = std::from_chars(end.data(), end.data() + end.size(), index);
    if (error != std::errc() || rest != end.data() + end.size() || index >= children.size())
        a.Fail("edges",
               "expected a child index in [0, " + std::to_string(children.size() - 1) +
                   "] or the name of a primitive child in 'edges', got '" + end + "'",
               element);
    return index;
}

}  // namespace

const NodeType& ControlledBlend::Description() {
    static const NodeType type{
        .name = "controlled",
        .summary =
            "max over the maximal cliques K of the edge graph of Σ_{i∈K} F_i: children blend "
            "only with their neighbours",
        .keys = {{"children", KeyKind::Children, true, "the nodes, at most 64", ""},
                 {"edges", KeyKind::Names, false,
                  "which children blend: each end a child's index (from 0) or the `name` of a "
                  "primitive that is a direct child",
                  "none (a union)"},
                 {"neighbours", KeyKind::Word, false,
                  "`chain`: each child also blends with the `reach` children before and after it "
                  "in the list (a repeated sequence: a shell's whorls), `ring`: the same with the "
                  "list closed",
                  "none"},
                 {"reach", KeyKind::Positive, false,
                  "a whole number: how far along the list `neighbours` reaches", "1"}},
        .build = [](NodeArgs& a) -> std::unique_ptr<Node> {
            auto children = a.TakeChildren("children");
            if (children.size() > MaxChildren)
                a.Fail("children", "expected at most " + std::to_string(MaxChildren) +
                                       " children in 'controlled'");
            std::vector<std::pair<size_t, size_t>> edges;
            if (a.Has("edges")) {
                for (size_t e = 0; e + 1 < a.Names("edges").size(); e += 2) {
                    const size_t from = EdgeEnd(a, e, children), to = EdgeEnd(a, e + 1, children);
                    if (from == to)
                        a.Fail("edges", "expected an edge between two different children", e);
                    edges.emplace_back(from, to);
                }
            }
            const double reach = a.NumberOr("reach", 1);
            if (reach != std::floor(reach) || reach > static_cast<double>(MaxChildren))
                a.Fail("reach", "expected 'reach' to be a whole number of children, at most " +
                                    std::to_string(MaxChildren));
            if (a.Has("reach") && !a.Has("neighbours"))
                a.Fail("reach", "'reach' needs 'neighbours: chain' or 'ring' beside it");
            if (a.Has("neighbours")) {
                const std::string& kind = a.Word("neighbours");
                if (kind != "chain" && kind != "ring")
                    a.Fail("neighbours",
                           "expected 'neighbours' to be chain or ring, got '" + kind + "'");
                const size_t n = children.size(), k = static_cast<size_t>(reach);
                for (size_t i = 0; i < n; ++i)
                    for (size_t j = 1; j <= k; ++j) {
                        const size_t next = i + j;
                        if (next < n)
                            edges.emplace_back(i, next);
                        else if (kind == "ring" && next % n != i)
                            edges.emplace_back(next % n, i);
                    }
            }
            return std::make_unique<ControlledBlend>(std::move(children), edges);
        }};
    return type;
}

}  // namespace blobtex
