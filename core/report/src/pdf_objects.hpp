// The reading half of the PDF signature (pdf_signature.cpp): PDF objects (ISO 32000-1 §7.3)
// parsed from the bytes with their positions kept, so that signing can copy them verbatim; the
// classic cross-reference table with its /Prev chain and the trailer (§7.5.4, §7.5.6); and the
// page tree down to the first page (§7.7.3).
//
// Only what QPdfWriter's files need is parsed: a classic xref table and direct objects; xref and
// object streams (PDF 1.5) are refused with a message, not misread. Every parse of hostile bytes
// is bounded (nesting depth, object numbers), as verify_pdf_signature reads untrusted files.
//
// Private to triaxcal_report: not installed, not part of the API.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QByteArray>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace triaxcal::report::detail {

// Deeper nesting than this is no real PDF; the limit keeps hostile input from overflowing the
// stack of the recursive parser.
inline constexpr int max_depth = 64;
// PDF readers allow 8,388,607 objects (ISO 32000-1 Annex C); a larger number is damage.
inline constexpr long long max_objects = 8388607;

/// "the PDF is damaged or not in a form TriaxCal can sign: " + `what`.
Error pdf_error(const std::string& what);

enum class Kind {
    null,
    boolean,
    number,
    reference,
    name,
    string,
    hex_string,
    array,
    dict,
    keyword
};

struct Object {
    Kind kind = Kind::null;
    qsizetype begin = 0; ///< the value's bytes in the file, [begin, end)
    qsizetype end = 0;
    bool integer = false;
    long long number = 0; ///< integer value, or a reference's object number
    int generation = 0;
    QByteArray text;           ///< name without '/', decoded string, raw hex digits, keyword
    std::vector<Object> items; ///< array elements
    std::vector<std::pair<Object, Object>> entries; ///< dictionary: name, value

    const Object* get(const char* key) const {
        for (const auto& [k, v] : entries) {
            if (k.text == key) {
                return &v;
            }
        }
        return nullptr;
    }
    bool is_int() const { return kind == Kind::number && integer; }

    // The destructor is defined out of line, where Object is complete: Clang (with libstdc++
    // 12) instantiates std::pair<Object, Object> for `entries` while deciding whether Object is
    // default-constructible, and an inline implicit destructor then needs that pair complete.
    Object() = default;
    Object(const Object&) = default;
    Object(Object&&) = default;
    Object& operator=(const Object&) = default;
    Object& operator=(Object&&) = default;
    ~Object();
};

bool is_space(char c);
bool is_digit(char c);

/// Reads objects from `data` starting at `pos`; `data` must outlive the parser.
class Parser {
public:
    Parser(const QByteArray& data, qsizetype pos) : d_(data), pos_(pos) {}

    Result<Object> object(int depth = 0);

    /// Consumes the keyword `k` if it comes next.
    bool keyword(const char* k);

    /// "num gen obj" and the object after it; `num` < 0 accepts any number.
    Result<Object> indirect(long long num);

    Error error_here(const std::string& what) const;

private:
    void skip_space();
    QByteArray regular_run(qsizetype from);
    void number(Object& o);
    Result<bool> dictionary(Object& o, int depth);
    Result<bool> literal_string(QByteArray& out);

    const QByteArray& d_;
    qsizetype pos_;
};

/// The cross-reference table, merged over all its sections, and the newest trailer.
struct Document {
    const QByteArray& pdf;
    std::map<long long, std::optional<qsizetype>> offsets; ///< nullopt: a free entry
    Object trailer;                                        ///< the newest
    qsizetype startxref = 0;

    Result<Object> load(long long num) const;
    Result<Object> resolve(const Object& o) const;
};

/// Reads the xref sections from the last startxref back along /Prev; `pdf` must outlive the
/// result.
Result<std::unique_ptr<Document>> read_document(const QByteArray& pdf);

struct FirstPage {
    long long number = 0;
    int generation = 0;
    Object dict;
};

/// The first leaf of the page tree under the catalog's /Pages.
Result<FirstPage> first_page(const Document& doc, const Object& catalog);

} // namespace triaxcal::report::detail
