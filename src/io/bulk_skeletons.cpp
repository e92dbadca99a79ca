#include "blobtex/io/bulk_skeletons.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <new>
#include <sstream>

#include "blobtex/core/error.h"

namespace blobtex {

namespace {

// Column roles of a row.
enum Role { X0, Y0, Z0, X1, Y1, Z1, Radius, Red, Green, Blue, RoleCount };

struct Columns {
    int index[RoleCount];  // the column of each role, or -1
    int count = 0;
};

bool HasLines(BulkKind kind) { return kind == BulkKind::Lines; }

// The positional layouts: points 3/4/6/7 columns, lines 6/7/9/10.
bool PositionalColumns(BulkKind kind, int count, Columns* out) {
    const int base = HasLines(kind) ? 6 : 3;
    const bool radius = count == base + 1 || count == base + 4;
    const bool color = count == base + 3 || count == base + 4;
    if (count != base && !radius && !color) return false;
    std::fill(std::begin(out->index), std::end(out->index), -1);
    for (int i = 0; i < base; ++i) out->index[i] = i;
    int next = base;
    if (radius) out->index[Radius] = next++;
    if (color)
        for (int c = Red; c <= Blue; ++c) out->index[c] = next++;
    out->count = count;
    return true;
}

std::string Layouts(BulkKind kind) {
    return HasLines(kind) ? "x0 y0 z0 x1 y1 z1 [radius] [r g b] (6, 7, 9 or 10 numbers)"
                          : "x y z [radius] [r g b] (3, 4, 6 or 7 numbers)";
}

// A field of a text row and its 1-based column.
struct Field {
    std::string_view text;
    int column;
};

void SplitRow(std::string_view line, bool comma, std::vector<Field>& out) {
    out.clear();
    size_t i = 0;
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    if (comma) {
        for (;;) {
            size_t end = line.find(',', i);
            if (end == std::string_view::npos) end = line.size();
            size_t a = i, b = end;
            while (a < b && space(line[a])) ++a;
            while (b > a && space(line[b - 1])) --b;
            out.push_back({line.substr(a, b - a), static_cast<int>(a + 1)});
            if (end == line.size()) break;
            i = end + 1;
        }
        return;
    }
    while (i < line.size()) {
        while (i < line.size() && space(line[i])) ++i;
        if (i >= line.size()) break;
        const size_t a = i;
        while (i < line.size() && !space(line[i])) ++i;
        out.push_back({line.substr(a, i - a), static_cast<int>(a + 1)});
    }
}

bool ParseNumber(std::string_view s, double* v) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    const char* end = s.data() + s.size();
    const auto r = std::from_chars(s.data(), end, *v);
    return r.ec == std::errc() && r.ptr == end && !s.empty();
}

// Checks a row's values and appends it.
class Collector {
  public:
    Collector(std::string path, BulkKind kind) : path_(std::move(path)), kind_(kind) {}
    void Start(const Columns& c) {
        columns_ = c;
        hasRadius_ = c.index[Radius] >= 0;
        hasColor_ = c.index[Red] >= 0;
    }
    const Columns& GetColumns() const { return columns_; }
    // values[role]; loc(role) gives the location of the role's field for errors.
    template <class Loc>
    void Add(const double* values, const Loc& loc) {
        for (int r = 0; r < RoleCount; ++r) {
            if (columns_.index[r] < 0) continue;
            if (!std::isfinite(values[r])) throw Error(loc(r), "expected a finite number");
            // As in scenes: beyond it, squared distances overflow.
            if (std::abs(values[r]) > 1e150)
                throw Error(loc(r), "expected a number of magnitude at most 1e150");
        }
        out.from.emplace_back(values[X0], values[Y0], values[Z0]);
        if (HasLines(kind_)) {
            out.to.emplace_back(values[X1], values[Y1], values[Z1]);
            const Vec3 a = out.from.back(), b = out.to.back();
            if (!(glm::length(b - a) > 1e-9 * std::max(1.0, glm::length(a))))
                throw Error(loc(X1), "degenerate line: its two end points must differ");
        }
        if (hasRadius_) {
            if (!(values[Radius] > 0)) throw Error(loc(Radius), "expected a positive radius");
            out.radius.push_back(values[Radius]);
        }
        if (hasColor_) {
            for (int c = Red; c <= Blue; ++c) {
                if (values[c] < 0) throw Error(loc(c), "expected a non-negative colour component");
                if (values[c] > 1e6)  // as in scenes: pixels are floats
                    throw Error(loc(c), "expected a colour component of at most 1e6");
            }
            out.color.emplace_back(values[Red], values[Green], values[Blue]);
        }
    }
    BulkSkeletons out;

  private:
    std::string path_;
    BulkKind kind_;
    Columns columns_;
    bool hasRadius_ = false, hasColor_ = false;
};

// A header row: every field is a known column name.
bool HeaderColumns(BulkKind kind, const std::vector<Field>& fields, Columns* out,
                   std::string* unknown, int* unknownColumn) {
    static const std::map<std::string, Role> pointNames = {
        {"x", X0},    {"y", Y0},   {"z", Z0},    {"radius", Radius}, {"r", Red},
        {"g", Green}, {"b", Blue}, {"red", Red}, {"green", Green},   {"blue", Blue}};
    static const std::map<std::string, Role> lineNames = {
        {"x0", X0},   {"y0", Y0},         {"z0", Z0},    {"x1", X1},   {"y1", Y1},
        {"z1", Z1},   {"radius", Radius}, {"r", Red},    {"g", Green}, {"b", Blue},
        {"red", Red}, {"green", Green},   {"blue", Blue}};
    const auto& names = HasLines(kind) ? lineNames : pointNames;
    std::fill(std::begin(out->index), std::end(out->index), -1);
    out->count = static_cast<int>(fields.size());
    for (size_t i = 0; i < fields.size(); ++i) {
        std::string name(fields[i].text);
        std::transform(name.begin(), name.end(), name.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        const auto it = names.find(name);
        if (it == names.end()) {
            *unknown = std::string(fields[i].text);
            *unknownColumn = fields[i].column;
            return false;
        }
        out->index[it->second] = static_cast<int>(i);
    }
    return true;
}

BulkSkeletons ReadText(const std::string& path, const std::string& text, BulkKind kind,
                       bool comma) {
    Collector collect(path, kind);
    std::vector<Field> fields;
    bool started = false;
    int lineNo = 0;
    size_t pos = 0;
    double values[RoleCount];
    while (pos < text.size()) {
        size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        const std::string_view line(text.data() + pos, end - pos);
        pos = end + 1;
        ++lineNo;
        const size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string_view::npos || line[first] == '#') continue;
        SplitRow(line, comma, fields);
        const auto loc = [&](int column) { return FileLoc{path, lineNo, column}; };
        if (!started) {
            started = true;
            Columns c;
            double probe;
            if (!ParseNumber(fields[0].text, &probe)) {  // a header row
                std::string unknown;
                int column = 1;
                if (!HeaderColumns(kind, fields, &c, &unknown, &column))
                    throw Error(loc(column), "unknown column '" + unknown +
                                                 "' in the header; expected " + Layouts(kind));
                for (int r = X0; r <= (HasLines(kind) ? Z1 : Z0); ++r)
                    if (c.index[r] < 0)
                        throw Error(loc(1), "the header lacks a coordinate column; expected " +
                                                Layouts(kind));
                if ((c.index[Red] >= 0) != (c.index[Green] >= 0) ||
                    (c.index[Red] >= 0) != (c.index[Blue] >= 0))
                    throw Error(loc(1), "the header names some colour columns but not all three");
                collect.Start(c);
                continue;
            }
            if (!PositionalColumns(kind, static_cast<int>(fields.size()), &c))
                throw Error(loc(1), "expected " + Layouts(kind) + ", got " +
                                        std::to_string(fields.size()) + " columns");
            collect.Start(c);
        }
        const Columns& c = collect.GetColumns();
        if (static_cast<int>(fields.size()) != c.count)
            throw Error(loc(fields.empty() ? 1 : fields.back().column),
                        "expected " + std::to_string(c.count) +
                            " columns like the first row, got " + std::to_string(fields.size()));
        for (int r = 0; r < RoleCount; ++r) {
            if (c.index[r] < 0) continue;
            const Field& f = fields[c.index[r]];
            if (!ParseNumber(f.text, &values[r]))
                throw Error(loc(f.column), "expected a number, got '" + std::string(f.text) + "'");
        }
        collect.Add(values, [&](int role) { return loc(fields[c.index[role]].column); });
    }
    if (collect.out.Count() == 0)
        throw Error(FileLoc{path, 1, 1}, "no rows: expected " + Layouts(kind));
    return std::move(collect.out);
}

// --- PLY ---------------------------------------------------------------------------------

struct PlyProperty {
    std::string name, type;
    bool list = false;
    int size = 0;  // bytes (binary, non-list)
};
struct PlyElement {
    std::string name;
    size_t count = 0;
    std::vector<PlyProperty> properties;
};

int PlyTypeSize(const std::string& t) {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" ||
        t == "float32")
        return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;
}
bool PlyIsInteger(const std::string& t) {
    return t != "float" && t != "float32" && t != "double" && t != "float64";
}

double DecodeBinary(const unsigned char* p, const std::string& t, bool bigEndian) {
    unsigned char b[8];
    const int n = PlyTypeSize(t);
    for (int i = 0; i < n; ++i) b[i] = bigEndian ? p[n - 1 - i] : p[i];
    const auto as = [&](auto v) {
        std::memcpy(&v, b, sizeof v);
        return static_cast<double>(v);
    };
    if (t == "char" || t == "int8") return as(int8_t{});
    if (t == "uchar" || t == "uint8") return as(uint8_t{});
    if (t == "short" || t == "int16") return as(int16_t{});
    if (t == "ushort" || t == "uint16") return as(uint16_t{});
    if (t == "int" || t == "int32") return as(int32_t{});
    if (t == "uint" || t == "uint32") return as(uint32_t{});
    if (t == "float" || t == "float32") return as(float{});
    return as(double{});
}

// A PLY file: its header, then the rows of the vertex element (elements before it skipped).
class PlyReader {
  public:
    PlyReader(const std::string& path, const std::string& text) : path_(path), text_(text) {}

    BulkSkeletons Read() {
        ReadHeader();
        for (const PlyElement& e : elements_) {
            if (e.name == "vertex") return ReadVertices(e);
            SkipElement(e);
        }
        throw Error(Here(), "PLY file without a 'vertex' element");
    }

  private:
    FileLoc Here(int column = 1) const { return FileLoc{path_, lineNo_, column}; }

    bool NextLine(std::string* line) {
        if (pos_ >= text_.size()) return false;
        size_t end = text_.find('\n', pos_);
        if (end == std::string::npos) end = text_.size();
        *line = text_.substr(pos_, end - pos_);
        if (!line->empty() && line->back() == '\r') line->pop_back();
        pos_ = end + 1;
        ++lineNo_;
        return true;
    }

    // Header: lines up to "end_header".
    void ReadHeader() {
        std::string line;
        if (!NextLine(&line) || line != "ply")
            throw Error(FileLoc{path_, 1, 1}, "expected a PLY file starting with 'ply'");
        for (;;) {
            if (!NextLine(&line)) throw Error(Here(), "PLY header without 'end_header'");
            std::istringstream in(line);
            std::string word;
            in >> word;
            if (word == "end_header") break;
            if (word == "comment" || word == "obj_info" || word.empty()) continue;
            if (word == "format") {
                in >> format_;
                if (format_ != "ascii" && format_ != "binary_little_endian" &&
                    format_ != "binary_big_endian")
                    throw Error(Here(), "unknown PLY format '" + format_ + "'");
            } else if (word == "element") {
                PlyElement e;
                long long count = -1;
                in >> e.name >> count;
                if (e.name.empty() || count < 0)
                    throw Error(Here(), "expected 'element NAME COUNT'");
                e.count = static_cast<size_t>(count);
                elements_.push_back(e);
            } else if (word == "property") {
                ReadProperty(in);
            } else {
                throw Error(Here(), "unexpected PLY header line '" + word + "'");
            }
        }
        if (format_.empty()) throw Error(FileLoc{path_, 2, 1}, "PLY header without 'format'");
        ascii_ = format_ == "ascii";
        bigEndian_ = format_ == "binary_big_endian";
    }

    void ReadProperty(std::istringstream& in) {
        if (elements_.empty()) throw Error(Here(), "PLY property before any element");
        PlyProperty p;
        in >> p.type;
        if (p.type == "list") {
            std::string countType;
            p.list = true;
            in >> countType >> p.type;
        }
        in >> p.name;
        p.size = PlyTypeSize(p.type);
        if (p.name.empty() || p.size == 0) throw Error(Here(), "expected 'property TYPE NAME'");
        elements_.back().properties.push_back(p);
    }

    // Skips the rows of an element before the vertices (fixed-size rows only when binary).
    void SkipElement(const PlyElement& e) {
        size_t rowBytes = 0;
        for (const PlyProperty& p : e.properties) {
            if (p.list && !ascii_)
                throw Error(Here(), "PLY element '" + e.name +
                                        "' with list properties before 'vertex' is not supported");
            rowBytes += static_cast<size_t>(p.size);
        }
        std::string line;
        // A count beyond the rows the file holds must end the read, not loop over nothing (or
        // overflow the byte offset).
        const auto truncated = [&] {
            return Error(Here(), "PLY element '" + e.name + "' ends before its " +
                                     std::to_string(e.count) + " rows");
        };
        if (ascii_) {
            for (size_t i = 0; i < e.count; ++i)
                if (!NextLine(&line)) throw truncated();
        } else {
            if (rowBytes > 0 && e.count > (text_.size() - std::min(pos_, text_.size())) / rowBytes)
                throw truncated();
            pos_ += rowBytes * e.count;
        }
    }

    // Which vertex properties are x, y, z, radius and colour; whether colours are 0-255.
    Columns VertexColumns(const PlyElement& e, bool* integerColor) const {
        Columns c;
        std::fill(std::begin(c.index), std::end(c.index), -1);
        c.count = static_cast<int>(e.properties.size());
        const std::map<std::string, Role> roles = {
            {"x", X0},    {"y", Y0},        {"z", Z0},     {"radius", Radius},
            {"red", Red}, {"green", Green}, {"blue", Blue}};
        for (size_t i = 0; i < e.properties.size(); ++i) {
            const PlyProperty& p = e.properties[i];
            if (p.list) throw Error(Here(), "PLY vertex list properties are not supported");
            const auto it = roles.find(p.name);
            if (it == roles.end()) continue;  // normals, alpha, ...: ignored
            c.index[it->second] = static_cast<int>(i);
            if (it->second >= Red) *integerColor = PlyIsInteger(p.type);
        }
        if (c.index[X0] < 0 || c.index[Y0] < 0 || c.index[Z0] < 0)
            throw Error(Here(), "PLY vertex element without x, y and z");
        if ((c.index[Red] >= 0) != (c.index[Green] >= 0) ||
            (c.index[Red] >= 0) != (c.index[Blue] >= 0))
            throw Error(Here(), "PLY vertex with some colour properties but not all three");
        return c;
    }

    // One ASCII vertex row into `row`, with each value's column.
    void ReadAsciiRow(const PlyElement& e, size_t v, std::vector<double>& row,
                      std::vector<int>& columns) {
        std::string line;
        if (!NextLine(&line))
            throw Error(Here(), "expected " + std::to_string(e.count) + " vertices, got " +
                                    std::to_string(v));
        SplitRow(line, false, fields_);
        if (fields_.size() != e.properties.size())
            throw Error(Here(), "expected " + std::to_string(e.properties.size()) +
                                    " vertex properties, got " + std::to_string(fields_.size()));
        for (size_t i = 0; i < fields_.size(); ++i) {
            columns[i] = fields_[i].column;
            if (!ParseNumber(fields_[i].text, &row[i]))
                throw Error(Here(fields_[i].column),
                            "expected a number, got '" + std::string(fields_[i].text) + "'");
        }
    }

    void ReadBinaryRow(const PlyElement& e, size_t v, int headerEnd, std::vector<double>& row) {
        for (size_t i = 0; i < e.properties.size(); ++i) {
            const PlyProperty& p = e.properties[i];
            if (pos_ + static_cast<size_t>(p.size) > text_.size())
                throw Error(FileLoc{path_, headerEnd, 1}, "binary PLY data ends at vertex " +
                                                              std::to_string(v) + " of " +
                                                              std::to_string(e.count));
            row[i] = DecodeBinary(reinterpret_cast<const unsigned char*>(text_.data()) + pos_,
                                  p.type, bigEndian_);
            pos_ += static_cast<size_t>(p.size);
        }
    }

    BulkSkeletons ReadVertices(const PlyElement& e) {
        bool integerColor = false;
        const Columns c = VertexColumns(e, &integerColor);
        Collector collect(path_, BulkKind::Points);
        collect.Start(c);
        const double colorScale = integerColor ? 1.0 / 255 : 1.0;
        std::vector<double> row(e.properties.size());
        double values[RoleCount];
        const int headerEnd = lineNo_;
        for (size_t v = 0; v < e.count; ++v) {
            std::vector<int> columns(e.properties.size(), 1);
            if (ascii_) {
                ReadAsciiRow(e, v, row, columns);
            } else {
                ReadBinaryRow(e, v, headerEnd, row);
            }
            const int rowLine = ascii_ ? lineNo_ : headerEnd;
            for (int r = 0; r < RoleCount; ++r) values[r] = c.index[r] >= 0 ? row[c.index[r]] : 0.0;
            for (int r = Red; r <= Blue; ++r) values[r] *= colorScale;
            collect.Add(values, [&](int role) {
                return FileLoc{path_, rowLine, columns[c.index[role]]};
            });
        }
        if (collect.out.Count() == 0) throw Error(Here(), "no vertices");
        return std::move(collect.out);
    }

    const std::string& path_;
    const std::string& text_;
    size_t pos_ = 0;
    int lineNo_ = 0;
    std::string format_;
    bool ascii_ = false, bigEndian_ = false;
    std::vector<PlyElement> elements_;
    std::vector<Field> fields_;
};

BulkSkeletons ReadPly(const std::string& path, const std::string& text) {
    return PlyReader(path, text).Read();
}

}  // namespace

namespace {
BulkSkeletons ReadBulkFile(const std::string& path, BulkKind kind) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(FileLoc{path}, "does not exist or is not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(FileLoc{path}, "cannot open");
    std::ostringstream buf;
    buf << in.rdbuf();
    const std::string text = buf.str();
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".ply") {
        if (HasLines(kind))
            throw Error(FileLoc{path}, "PLY files hold points only; give lines as .csv or .xyz");
        return ReadPly(path, text);
    }
    if (ext == ".csv") return ReadText(path, text, kind, true);
    if (ext == ".xyz" || ext == ".txt" || ext == ".tsv") return ReadText(path, text, kind, false);
    throw Error(FileLoc{path},
                "unknown data file type '" + ext + "'; expected .csv, .xyz, .txt, .tsv or .ply");
}
}  // namespace

BulkSkeletons ReadBulkSkeletons(const std::string& path, BulkKind kind) {
    try {
        return ReadBulkFile(path, kind);
    } catch (const std::bad_alloc&) {
        throw Error(FileLoc{path}, "out of memory while reading the data file");
    }
}

}  // namespace blobtex
