// libxml2 plumbing shared by the DCC writer (dcc.cpp) and its schema validation (dcc_schema.cpp):
// string casts, owning pointers, error collection and a network-free parser. Private to core/report.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>

#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::report::detail {

inline constexpr const char* dcc_xsd_url = "https://ptb.de/dcc/v3.1.2/dcc.xsd";
inline constexpr const char* si_xsd_url = "https://ptb.de/si/v2.1.0/SI_Format.xsd";

inline const xmlChar* xc(const char* s) {
    return reinterpret_cast<const xmlChar*>(s);
}
inline std::string to_std(const xmlChar* s) {
    return s ? reinterpret_cast<const char*>(s) : "";
}

struct DocFree {
    void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using DocPtr = std::unique_ptr<xmlDoc, DocFree>;

struct Messages {
    std::vector<std::string> lines;
    static void collect(void* self, xmlErrorPtr e) {
        auto& m = *static_cast<Messages*>(self);
        std::string msg = to_std(xc(e->message));
        while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) {
            msg.pop_back();
        }
        m.lines.push_back((e->line > 0 ? "line " + std::to_string(e->line) + ": " : "") + msg);
    }
    std::string joined() const {
        constexpr std::size_t shown = 10;
        std::string out;
        for (std::size_t i = 0; i < lines.size() && i < shown; ++i) {
            out += (i ? "; " : "") + lines[i];
        }
        if (lines.size() > shown) {
            out += "; and " + std::to_string(lines.size() - shown) + " more";
        }
        return out.empty() ? "no message from libxml2" : out;
    }
};

// Routes this thread's libxml2 parser messages into `m` while alive (libxml2 keeps the handler
// per thread).
class CaptureErrors {
public:
    explicit CaptureErrors(Messages& m)
        : handler_(xmlStructuredError), context_(xmlStructuredErrorContext) {
        xmlSetStructuredErrorFunc(&m, &Messages::collect);
    }
    ~CaptureErrors() { xmlSetStructuredErrorFunc(context_, handler_); }
    CaptureErrors(const CaptureErrors&) = delete;
    CaptureErrors& operator=(const CaptureErrors&) = delete;

private:
    xmlStructuredErrorFunc handler_;
    void* context_;
};

inline Result<DocPtr> parse(std::string_view xml, Messages& m) {
    if (xml.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        return make_error("the DCC is too large to read");
    }
    xmlInitParser(); // idempotent and locked inside libxml2: safe from any thread
    CaptureErrors capture(m);
    DocPtr doc(xmlReadMemory(xml.data(), static_cast<int>(xml.size()), "dcc.xml", nullptr,
                             XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOWARNING));
    if (!doc) {
        return make_error("the DCC is not well-formed XML: " + m.joined());
    }
    return doc;
}

} // namespace triaxcal::report::detail
