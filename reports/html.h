// Purpose: small pieces every HTML page of the reports shares: escaping, base64 data URIs
// (figures inlined, so a page is one self-contained file), the style sheet and the
// optional table-sorting script.
#pragma once

#include <string>
#include <string_view>

namespace surecover::reports {

// Text safe inside an element or a quoted attribute (& < > " ' escaped).
std::string escape_html(std::string_view text);

// Standard base64 (RFC 4648, with padding), through OpenSSL's EVP_EncodeBlock.
std::string base64(std::string_view bytes);

// "data:MIME;base64,..." of the bytes.
std::string data_uri(std::string_view mime, std::string_view bytes);

// href of a relative path: each segment percent-encoded where URLs need it.
std::string relative_href(const std::string& relative_path);

// <!doctype html> ... <body>: UTF-8, the title, the shared style sheet.
std::string page_head(const std::string& title);
// The table-sorting script (click a header; numbers sort as numbers) and </body></html>.
// Tables with class "sortable" take part; without JavaScript they read as written.
std::string page_tail();

// Fixed-point text of a number for tables ("0.9812"), or "" for none.
std::string fixed(double value, int decimals);

}  // namespace surecover::reports
