// Purpose: shared HTML helpers.
#include "reports/html.h"

#include <openssl/evp.h>

#include <cstdio>
#include <vector>

namespace surecover::reports {

std::string escape_html(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64(std::string_view bytes) {
  std::vector<unsigned char> out(4 * ((bytes.size() + 2) / 3) + 1);
  const int n = EVP_EncodeBlock(out.data(), reinterpret_cast<const unsigned char*>(bytes.data()),
                                static_cast<int>(bytes.size()));
  return std::string(reinterpret_cast<const char*>(out.data()), static_cast<std::size_t>(n));
}

std::string data_uri(std::string_view mime, std::string_view bytes) {
  return "data:" + std::string(mime) + ";base64," + base64(bytes);
}

std::string relative_href(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const char ch : path) {
    const auto c = static_cast<unsigned char>(ch);
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '_' || c == '.' || c == '~' || c == '/';
    if (plain) {
      out += ch;
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string page_head(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<title>" + escape_html(title) + "</title>\n"
         "<style>\n"
         "body{font-family:'DejaVu Sans',Verdana,sans-serif;margin:1.5em auto;max-width:78em;padding:0 1em;color:#111;background:#fff}\n"
         "h1{font-size:1.5em}h2{font-size:1.2em;margin-top:1.8em;border-bottom:1px solid #ccc}\n"
         "table{border-collapse:collapse;margin:0.5em 0;font-size:0.9em}\n"
         "th,td{border:1px solid #bbb;padding:0.2em 0.5em;text-align:right}\n"
         "th{background:#eee}td.text,th.text{text-align:left}\n"
         "table.sortable th{cursor:pointer}\n"
         "tr.failed td{background:#fde0dc}tr.regression td{background:#fde0dc}tr.better td{background:#e2f4e4}\n"
         "dl.meta{display:grid;grid-template-columns:max-content auto;gap:0.2em 1em}dl.meta dt{font-weight:bold}dl.meta dd{margin:0}\n"
         "img.figure{max-width:100%;height:auto;border:1px solid #ddd}\n"
         "code{font-size:0.9em}.note{color:#555}\n"
         "</style>\n</head>\n<body>\n";
}

std::string page_tail() {
  // Sorts a table body by the clicked column: numbers by value, text by collation. Rows
  // keep their order when JavaScript is off.
  return "<script>\n"
         "document.querySelectorAll('table.sortable').forEach(function (table) {\n"
         "  table.querySelectorAll('thead th').forEach(function (th, column) {\n"
         "    th.addEventListener('click', function () {\n"
         "      var body = table.tBodies[0];\n"
         "      var rows = Array.prototype.slice.call(body.rows);\n"
         "      var up = th.getAttribute('data-order') !== 'up';\n"
         "      table.querySelectorAll('thead th').forEach(function (o) { o.removeAttribute('data-order'); });\n"
         "      th.setAttribute('data-order', up ? 'up' : 'down');\n"
         "      var key = function (row) {\n"
         "        var cell = row.cells[column];\n"
         "        var text = cell ? cell.textContent.trim() : '';\n"
         "        var number = parseFloat(text);\n"
         "        return isNaN(number) || !/^[-+]?[0-9.]/.test(text) ? text : number;\n"
         "      };\n"
         "      rows.sort(function (a, b) {\n"
         "        var x = key(a), y = key(b), c;\n"
         "        if (typeof x === 'number' && typeof y === 'number') c = x - y;\n"
         "        else c = String(x).localeCompare(String(y));\n"
         "        return up ? c : -c;\n"
         "      });\n"
         "      rows.forEach(function (row) { body.appendChild(row); });\n"
         "    });\n"
         "  });\n"
         "});\n"
         "</script>\n</body>\n</html>\n";
}

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace surecover::reports
