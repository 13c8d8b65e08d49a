// The PDF object parser, the cross-reference table and the page tree of pdf_objects.hpp.
#include "pdf_objects.hpp"

#include <QByteArrayView>

#include <set>
#include <string>
#include <string_view>

namespace triaxcal::report::detail {

namespace {

constexpr std::string_view damaged = "the PDF is damaged or not in a form TriaxCal can sign: ";

bool is_delimiter(char c) {
    return QByteArrayView("()<>[]{}/%").contains(c);
}
bool is_regular(char c) {
    return !is_space(c) && !is_delimiter(c);
}

} // namespace

Error pdf_error(const std::string& what) {
    return make_error(std::string(damaged) + what);
}

bool is_space(char c) {
    return c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\f' || c == '\0';
}
bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

// ---- PDF objects (§7.3) ----------------------------------------------------------------------

Object::~Object() = default;

Result<Object> Parser::object(int depth) {
    skip_space();
    if (pos_ >= d_.size()) {
        return pdf_error("unexpected end of file");
    }
    if (depth > max_depth) {
        return error_here("objects nested too deeply");
    }
    Object o;
    o.begin = pos_;
    const char c = d_[pos_];
    if (c == '/') {
        o.kind = Kind::name;
        o.text = regular_run(pos_ + 1);
    } else if (c == '(') {
        o.kind = Kind::string;
        if (auto r = literal_string(o.text); !r) {
            return r.error();
        }
    } else if (c == '<' && pos_ + 1 < d_.size() && d_[pos_ + 1] == '<') {
        o.kind = Kind::dict;
        if (auto r = dictionary(o, depth); !r) {
            return r.error();
        }
    } else if (c == '<') {
        o.kind = Kind::hex_string;
        const qsizetype close = d_.indexOf('>', pos_);
        if (close < 0) {
            return error_here("unterminated hex string");
        }
        o.text = d_.mid(pos_ + 1, close - pos_ - 1);
        pos_ = close + 1;
    } else if (c == '[') {
        o.kind = Kind::array;
        ++pos_;
        for (skip_space(); pos_ < d_.size() && d_[pos_] != ']'; skip_space()) {
            auto item = object(depth + 1);
            if (!item) {
                return item.error();
            }
            o.items.push_back(std::move(*item));
        }
        if (pos_ >= d_.size()) {
            return pdf_error("unterminated array");
        }
        ++pos_;
    } else if (is_digit(c) || c == '+' || c == '-' || c == '.') {
        number(o);
    } else if (is_regular(c)) {
        o.text = regular_run(pos_);
        o.kind = o.text == "true" || o.text == "false" ? Kind::boolean
                 : o.text == "null"                    ? Kind::null
                                                       : Kind::keyword;
    } else {
        return error_here("unexpected character");
    }
    o.end = pos_;
    return o;
}

bool Parser::keyword(const char* k) {
    const qsizetype saved = pos_;
    skip_space();
    if (pos_ < d_.size() && is_regular(d_[pos_]) && regular_run(pos_) == k) {
        return true;
    }
    pos_ = saved;
    return false;
}

Result<Object> Parser::indirect(long long num) {
    auto n = object();
    auto g = n ? object() : n;
    if (!n || !g || !n->is_int() || !g->is_int() || (num >= 0 && n->number != num) ||
        !keyword("obj")) {
        return error_here("expected the start of object " + std::to_string(num));
    }
    return object();
}

Error Parser::error_here(const std::string& what) const {
    return pdf_error(what + " at byte " + std::to_string(pos_));
}

void Parser::skip_space() {
    while (pos_ < d_.size()) {
        if (is_space(d_[pos_])) {
            ++pos_;
        } else if (d_[pos_] == '%') {
            while (pos_ < d_.size() && d_[pos_] != '\n' && d_[pos_] != '\r') {
                ++pos_;
            }
        } else {
            break;
        }
    }
}

QByteArray Parser::regular_run(qsizetype from) {
    pos_ = from;
    while (pos_ < d_.size() && is_regular(d_[pos_])) {
        ++pos_;
    }
    return d_.mid(from, pos_ - from);
}

void Parser::number(Object& o) {
    o.kind = Kind::number;
    const QByteArray digits = regular_run(pos_);
    bool ok = false;
    o.number = digits.toLongLong(&ok);
    o.integer = ok;
    if (!ok) {
        return; // a real, only ever copied verbatim
    }
    // "num gen R" is a reference; anything else leaves the integer alone.
    const qsizetype after = pos_;
    skip_space();
    const qsizetype gen_at = pos_;
    const QByteArray gen = pos_ < d_.size() && is_digit(d_[pos_]) ? regular_run(pos_) : "";
    const bool gen_ok = !gen.isEmpty() && gen_at > after;
    if (gen_ok && keyword("R")) {
        o.kind = Kind::reference;
        o.generation = gen.toInt();
        return;
    }
    pos_ = after;
}

Result<bool> Parser::dictionary(Object& o, int depth) {
    pos_ += 2;
    for (;;) {
        skip_space();
        if (d_.mid(pos_, 2) == ">>") {
            pos_ += 2;
            return true;
        }
        auto key = object(depth + 1);
        if (!key) {
            return key.error();
        }
        if (key->kind != Kind::name) {
            return error_here("a dictionary key is not a name");
        }
        auto value = object(depth + 1);
        if (!value) {
            return value.error();
        }
        o.entries.emplace_back(std::move(*key), std::move(*value));
    }
}

Result<bool> Parser::literal_string(QByteArray& out) {
    int nesting = 0;
    for (++pos_; pos_ < d_.size(); ++pos_) {
        const char c = d_[pos_];
        if (c == '\\' && pos_ + 1 < d_.size()) {
            const char e = d_[++pos_];
            static constexpr std::string_view from = "nrtbf()\\", to = "\n\r\t\b\f()\\";
            if (const auto i = from.find(e); i != std::string_view::npos) {
                out += to[i];
            } else if (e >= '0' && e <= '7') {
                int v = 0;
                for (int n = 0; n < 3 && pos_ < d_.size() && d_[pos_] >= '0' && d_[pos_] <= '7';
                     ++n, ++pos_) {
                    v = v * 8 + (d_[pos_] - '0');
                }
                --pos_;
                out += static_cast<char>(v & 0xff);
            } // else: a line continuation or an unknown escape, both dropped (§7.3.4.2)
        } else if (c == '(') {
            ++nesting;
            out += c;
        } else if (c == ')' && nesting-- == 0) {
            ++pos_;
            return true;
        } else {
            out += c;
        }
    }
    return pdf_error("unterminated string");
}

// ---- The cross-reference table (§7.5.4) and object lookup -------------------------------------

Result<Object> Document::load(long long num) const {
    const auto it = offsets.find(num);
    if (it == offsets.end() || !it->second || *it->second >= pdf.size()) {
        return pdf_error("object " + std::to_string(num) +
                         " is not in the cross-reference table (object streams are not "
                         "supported)");
    }
    return Parser(pdf, *it->second).indirect(num);
}

Result<Object> Document::resolve(const Object& o) const {
    return o.kind == Kind::reference ? load(o.number) : Result<Object>(o);
}

namespace {

// One xref section and its trailer; returns the trailer's /Prev, the offset of the section
// before it, if any.
Result<std::optional<long long>> read_xref_section(Document& doc, qsizetype at, bool newest) {
    Parser p(doc.pdf, at);
    if (!p.keyword("xref")) {
        if (Parser(doc.pdf, at).indirect(-1)) {
            return pdf_error("it has a cross-reference stream (PDF 1.5 or later) instead of a "
                             "cross-reference table; sign the PDF as TriaxCal writes it");
        }
        return pdf_error("startxref (" + std::to_string(at) +
                         ") does not point to a cross-reference table");
    }
    std::map<long long, std::optional<qsizetype>> section;
    while (!p.keyword("trailer")) {
        auto first = p.object();
        auto count = first ? p.object() : first;
        // Bounding the numbers keeps first + i from overflowing.
        if (!first || !count || !first->is_int() || !count->is_int() || first->number < 0 ||
            count->number < 0 || first->number + count->number > max_objects + 1) {
            return p.error_here("bad cross-reference subsection header");
        }
        for (long long i = 0; i < count->number; ++i) {
            auto offset = p.object();
            auto gen = offset ? p.object() : offset;
            const bool in_use = p.keyword("n");
            if (!offset || !gen || !offset->is_int() || !gen->is_int() || offset->number < 0 ||
                (!in_use && !p.keyword("f"))) {
                return p.error_here("bad cross-reference entry");
            }
            section.try_emplace(first->number + i,
                                in_use ? std::optional<qsizetype>(offset->number) : std::nullopt);
        }
    }
    auto trailer = p.object();
    if (!trailer || trailer->kind != Kind::dict) {
        return p.error_here("the trailer is not a dictionary");
    }
    // Sections are read newest first: an entry already known was replaced by an update, and
    // merge() keeps it.
    doc.offsets.merge(section);
    const Object* prev = trailer->get("Prev");
    std::optional<long long> result;
    if (prev != nullptr && prev->is_int() && prev->number >= 0) {
        result = prev->number;
    }
    if (newest) {
        doc.trailer = std::move(*trailer);
    }
    return result;
}

} // namespace

Result<std::unique_ptr<Document>> read_document(const QByteArray& pdf) {
    if (!pdf.startsWith("%PDF-")) {
        return make_error("the file is not a PDF (it does not begin with \"%PDF-\")");
    }
    const qsizetype tail = pdf.lastIndexOf("startxref");
    if (tail < 0) {
        return pdf_error("it has no startxref at its end (a truncated file?)");
    }
    auto start = Parser(pdf, tail + 9).object();
    if (!start || !start->is_int() || start->number <= 0 || start->number >= pdf.size()) {
        return pdf_error("the number after startxref is not an offset into the file");
    }
    auto doc = std::make_unique<Document>(Document{pdf, {}, {}, start->number});
    std::set<long long> visited;
    for (std::optional<long long> at = start->number; at && visited.insert(*at).second;) {
        auto prev = read_xref_section(*doc, *at, visited.size() == 1);
        if (!prev) {
            return prev.error();
        }
        at = *prev;
    }
    return doc;
}

// ---- The page tree (§7.7.3) -------------------------------------------------------------------

Result<FirstPage> first_page(const Document& doc, const Object& catalog) {
    const Object* pages = catalog.get("Pages");
    if (pages == nullptr || pages->kind != Kind::reference) {
        return pdf_error("the catalog has no /Pages reference");
    }
    FirstPage page{pages->number, pages->generation, {}};
    for (int depth = 0; depth < max_depth; ++depth) {
        auto node = doc.load(page.number);
        if (!node || node->kind != Kind::dict) {
            return node ? pdf_error("a page tree node is not a dictionary") : node.error();
        }
        const Object* type = node->get("Type");
        if (type != nullptr && type->kind == Kind::name && type->text == "Page") {
            page.dict = std::move(*node);
            return page;
        }
        const Object* kids_ref = node->get("Kids");
        auto kids = kids_ref ? doc.resolve(*kids_ref) : pdf_error("a page tree node has no /Kids");
        if (!kids) {
            return kids.error();
        }
        if (kids->kind != Kind::array || kids->items.empty() ||
            kids->items.front().kind != Kind::reference) {
            return pdf_error("the page tree has no first page");
        }
        page.number = kids->items.front().number;
        page.generation = kids->items.front().generation;
    }
    return pdf_error("the page tree is nested too deeply");
}

} // namespace triaxcal::report::detail
