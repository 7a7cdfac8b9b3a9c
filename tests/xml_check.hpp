#pragma once
// Parses a document with libxml2 (an independent XML parser) and counts elements.

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <string>
#include <string_view>

namespace mog::test {

struct XmlSummary {
  bool ok = false;
  std::string root;
  int polygons = 0;
  int texts = 0;
  std::string all_text;
};

inline void walk(xmlNode* n, XmlSummary& s) {
  for (; n != nullptr; n = n->next) {
    if (n->type == XML_ELEMENT_NODE) {
      const std::string name = reinterpret_cast<const char*>(n->name);
      s.polygons += name == "polygon" ? 1 : 0;
      if (name == "text") {
        ++s.texts;
        xmlChar* c = xmlNodeGetContent(n);
        s.all_text += reinterpret_cast<const char*>(c);
        s.all_text += '\n';
        xmlFree(c);
      }
    }
    walk(n->children, s);
  }
}

inline XmlSummary parse_xml(std::string_view text) {
  XmlSummary s;
  xmlDoc* doc = xmlReadMemory(text.data(), static_cast<int>(text.size()), "in.svg", nullptr, XML_PARSE_NONET);
  if (doc == nullptr) return s;
  xmlNode* root = xmlDocGetRootElement(doc);
  s.ok = root != nullptr;
  if (root != nullptr) s.root = reinterpret_cast<const char*>(root->name);
  walk(root, s);
  xmlFreeDoc(doc);
  return s;
}

}  // namespace mog::test
