// CML writer (hand-written for speed: a million atoms in well under a second) and reader
// (tinyxml2) for our CML, Open Babel's (attribute and array forms, crystal + fractional
// coordinates) and CML 1 as the dissertation's Polys stylesheets used it (<float
// builtin="x3">, <string builtin="elementType">, <string builtin="atomRef">).
#include <tinyxml2.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <unordered_map>

#include "base/utf8.h"
#include "base/xml_scan.h"
#include "chem/builder.h"
#include "chem/molecule.h"
#include "chem/secondary.h"

namespace sx3d::chem {
namespace {

constexpr const char* kCmlNamespace = "http://www.xml-cml.org/schema";
constexpr const char* kOurNamespace = "http://shaderx3d.org/ns/pdb";

// ---------------------------------------------------------------- writing

void append_escaped(std::string& out, std::string_view s) {
  // Bytes that are not UTF-8 are Latin-1 characters; controls XML cannot hold are U+FFFD.
  std::string fixed;
  if (!is_xml_text(s)) [[unlikely]] {
    fixed = to_xml_text(s);
    s = fixed;
  }
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\t':
        out += "&#9;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {  // \n and \r, kept in attributes
          out += "&#";
          out += std::to_string(static_cast<unsigned char>(c));
          out += ';';
        } else {
          out += c;
        }
    }
  }
}

using detail::append_float;
using detail::append_int;

void attr(std::string& out, const char* name, std::string_view value) {
  out += ' ';
  out += name;
  out += "=\"";
  append_escaped(out, value);
  out += '"';
}

void attr_int(std::string& out, const char* name, int64_t value) {
  out += ' ';
  out += name;
  out += "=\"";
  append_int(out, value);
  out += '"';
}

void attr_float(std::string& out, const char* name, float value, int decimals) {
  out += ' ';
  out += name;
  out += "=\"";
  append_float(out, value, decimals);
  out += '"';
}

const char* order_code(BondOrder o) {
  switch (o) {
    case BondOrder::Double:
      return "2";
    case BondOrder::Triple:
      return "3";
    case BondOrder::Aromatic:
      return "A";
    default:
      return "1";
  }
}

}  // namespace

std::string write_cml(const Molecule& mol, const CmlOptions& options) {
  std::string out;
  out.reserve(mol.atoms.size() * 260 + mol.bonds.size() * 60 + mol.kept_text.size() * 2 + 1024);
  const bool sx = options.pdb_fields;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<cml xmlns=\"";
  out += kCmlNamespace;
  out += '"';
  if (sx) {
    out += " xmlns:sx=\"";
    out += kOurNamespace;
    out += '"';
  }
  out += ">\n <molecule id=\"m1\"";
  if (!mol.title.empty()) attr(out, "title", mol.title);
  if (sx && !mol.id_code.empty()) attr(out, "sx:idCode", mol.id_code);
  out += ">\n";
  if (mol.cell.present) {
    const Cell& c = mol.cell;
    out += "  <crystal>\n";
    const char* titles[] = {"a", "b", "c", "alpha", "beta", "gamma"};
    const float values[] = {c.a, c.b, c.c, c.alpha, c.beta, c.gamma};
    for (int i = 0; i < 6; ++i) {
      out += "   <scalar";
      attr(out, "title", titles[i]);
      attr(out, "units", i < 3 ? "units:angstrom" : "units:degree");
      out += '>';
      append_float(out, values[i], 2);
      out += "</scalar>\n";
    }
    if (c.space_group[0]) {
      out += "   <symmetry";
      attr(out, "spaceGroup", c.space_group);
      out += "/>\n";
    }
    out += "  </crystal>\n";
  }
  if (sx) {
    // The helices and strands the file states (secondary.h), one CML property each:
    // <propertyList dictRef="sx:secondaryStructure"> holding <property dictRef="sx:helix"
    // (or "sx:strand") sx:chain sx:resSeq [sx:iCode] [sx:endChain] sx:endResSeq [sx:endICode]
    // [sx:helixClass]/>, residues named as the atoms' sx: attributes name them.
    std::vector<SecondaryRange> ranges = stated_secondary(mol);
    if (!ranges.empty()) {
      out += "  <propertyList dictRef=\"sx:secondaryStructure\">\n";
      for (const SecondaryRange& g : ranges) {
        out += "   <property dictRef=\"";
        out += g.strand ? "sx:strand" : "sx:helix";
        out += '"';
        attr(out, "sx:chain", g.chain);
        attr_int(out, "sx:resSeq", g.seqnum);
        if (g.icode) attr(out, "sx:iCode", std::string_view(&g.icode, 1));
        if (std::strcmp(g.chain, g.end_chain) != 0) attr(out, "sx:endChain", g.end_chain);
        attr_int(out, "sx:endResSeq", g.end_seqnum);
        if (g.end_icode) attr(out, "sx:endICode", std::string_view(&g.end_icode, 1));
        if (!g.strand && g.helix_class) attr_int(out, "sx:helixClass", g.helix_class);
        out += "/>\n";
      }
      out += "  </propertyList>\n";
    }
  }
  if (sx && !mol.kept.empty()) {
    // Records the model does not use, in file order; `at` is the number of atoms before.
    out += "  <sx:records>\n";
    for (const KeptRecord& k : mol.kept) {
      out += "   <sx:r";
      attr_int(out, "at", k.atoms_before);
      out += '>';
      append_escaped(out, mol.kept_line(k));
      out += "</sx:r>\n";
    }
    out += "  </sx:records>\n";
  }
  const bool several_models =
      mol.models.size() > 1 || (mol.models.size() == 1 && mol.models[0].number != 1);
  out += "  <atomArray>\n";
  for (size_t i = 0; i < mol.atoms.size(); ++i) {
    const Atom& a = mol.atoms[i];
    out += "   <atom id=\"a";
    append_int(out, static_cast<int64_t>(i + 1));
    out += "\" elementType=\"";
    if (a.element == kDeuterium)
      out += "H\" isotopeNumber=\"2";
    else if (a.element == kUnknownElement)
      out += "Du";
    else
      out += element_info(a.element).symbol;
    out += '"';
    attr_float(out, "x3", a.x, 3);
    attr_float(out, "y3", a.y, 3);
    attr_float(out, "z3", a.z, 3);
    if (a.charge) attr_int(out, "formalCharge", a.charge);
    if (sx) {
      const Residue& r = mol.residues[a.residue];
      const Chain& c = mol.chains[r.chain];
      attr_float(out, "occupancy", a.occupancy, 2);
      attr_int(out, "sx:serial", a.serial);
      attr(out, "sx:name", a.name);
      if (a.altloc) attr(out, "sx:altLoc", std::string_view(&a.altloc, 1));
      attr(out, "sx:resName", r.name);
      attr_int(out, "sx:resSeq", r.seqnum);
      if (r.icode) attr(out, "sx:iCode", std::string_view(&r.icode, 1));
      attr(out, "sx:chain", c.name);
      if (r.segment[0]) attr(out, "sx:segId", r.segment_id());
      attr_float(out, "sx:b", a.b_iso, 2);
      if (a.is_het()) out += " sx:het=\"1\"";
      if (a.flags & kNameColumn13) out += " sx:col13=\"1\"";
      if (several_models) attr_int(out, "sx:model", mol.models[c.model].number);
      // A chain entry that repeats the previous entry's name (a TER between them).
      bool chain_start = r.atom_begin == i && c.residue_begin == a.residue;
      if (chain_start && r.chain > 0) {
        const Chain& prev = mol.chains[r.chain - 1];
        if (prev.model == c.model && std::strcmp(prev.name, c.name) == 0)
          out += " sx:newChain=\"1\"";
      }
    }
    out += "/>\n";
  }
  out += "  </atomArray>\n";
  if (!mol.bonds.empty()) {
    out += "  <bondArray>\n";
    for (const Bond& b : mol.bonds) {
      out += "   <bond atomRefs2=\"a";
      append_int(out, b.a + 1);
      out += " a";
      append_int(out, b.b + 1);
      out += "\" order=\"";
      out += order_code(b.order);
      out += '"';
      if (sx) attr(out, "sx:source", bond_source_name(b.source));
      out += "/>\n";
    }
    out += "  </bondArray>\n";
  }
  out += " </molecule>\n</cml>\n";
  return out;
}

// ---------------------------------------------------------------- reading

namespace {

using tinyxml2::XMLElement;

std::string_view local_name(const XMLElement* e) {
  std::string_view n = e->Name();
  size_t colon = n.find(':');
  return colon == std::string_view::npos ? n : n.substr(colon + 1);
}

std::vector<std::string_view> words(const char* s) {
  std::vector<std::string_view> out;
  if (!s) return out;
  std::string_view v(s);
  size_t i = 0;
  while (i < v.size()) {
    while (i < v.size() && (v[i] == ' ' || v[i] == '\t' || v[i] == '\n' || v[i] == '\r')) ++i;
    size_t j = i;
    while (j < v.size() && !(v[j] == ' ' || v[j] == '\t' || v[j] == '\n' || v[j] == '\r')) ++j;
    if (j > i) out.push_back(v.substr(i, j - i));
    i = j;
  }
  return out;
}

// An attribute by local name, whatever its prefix (Open Babel's files use no prefix; ours
// put the PDB fields under sx:).
const char* attribute(const XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  if (v) return v;
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    std::string_view n = a->Name();
    size_t colon = n.find(':');
    if (colon != std::string_view::npos && n.substr(colon + 1) == name &&
        n.substr(0, colon) != "xmlns")
      return a->Value();
  }
  return nullptr;
}

struct Cart {
  float x = 0, y = 0, z = 0;
};

// Deeper than this, elements are refused (CML needs four levels; tinyxml2 stops at 100).
constexpr size_t kMaxDepth = 100;

// Where the XML stops being well-formed, in words (base/xml_scan.h), or nesting past
// kMaxDepth: the first found, scanning no further than the fault.
std::optional<XmlProblem> xml_problem(std::string_view s) {
  size_t depth = 0;
  std::optional<XmlProblem> deep;
  std::optional<XmlProblem> markup = scan_xml(s, [&](const XmlTag& t) {
    if (t.kind == XmlTag::kEnd) {
      depth -= depth > 0;
    } else if (t.kind == XmlTag::kStart && ++depth > kMaxDepth) {
      deep = XmlProblem{t.begin, "elements nested deeper than " + std::to_string(kMaxDepth) +
                                     " levels (a CML file needs four)"};
      return false;
    }
    return true;
  });
  if (markup) return markup;
  if (deep) return deep;
  return find_xml_problem(s);
}

// tinyxml2's error codes in words, for what the scan above does not find.
const char* xml_error_words(tinyxml2::XMLError e) {
  switch (e) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      return "the document is empty";
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      return "an element that is not well-formed";
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      return "an attribute that is not well-formed";
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      return "text that is not well-formed (an entity or a '<'?)";
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      return "an end tag that does not match its start tag";
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
      return "elements nested too deep";
    default:
      return "the XML is not well-formed";
  }
}

class CmlReader {
 public:
  CmlReader(std::string_view bytes, const std::string& name, const ReadOptions& options,
            Molecule& mol)
      : bytes_(bytes), name_(name), mol_(mol), builder_(mol, options) {}

  void run() {
    tinyxml2::XMLDocument doc(true, tinyxml2::PRESERVE_WHITESPACE);
    // tinyxml2 knows only the line of what it refuses: the scan finds where and what, and
    // bounds the nesting first.
    if (std::optional<XmlProblem> p = xml_problem(bytes_))
      throw ParseError(detail::locate(bytes_, p->offset, name_),
                       "expected well-formed XML: " + p->message);
    tinyxml2::XMLError rc = doc.Parse(bytes_.data(), bytes_.size());
    if (rc != tinyxml2::XML_SUCCESS) {
      throw ParseError(SourceLocation{name_, doc.ErrorLineNum(), 1},
                       std::string("expected well-formed XML: ") + xml_error_words(rc));
    }
    const XMLElement* root = doc.RootElement();
    if (!root) fail(nullptr, nullptr, "expected a <cml> or <molecule> root element");
    find_molecules(root);
    if (molecules_ == 0)
      fail(root, nullptr, "expected a <molecule> with an <atomArray>, found none");
    if (serials_.empty()) fail(root, nullptr, "expected atoms in the <atomArray>, found none");
    builder_.finish(pending_);
    for (Atom& a : mol_.atoms) a.serial = serials_[static_cast<size_t>(a.serial)];
  }

 private:
  // Column of `attr` (or of the element) on the element's line, for messages.
  [[noreturn]] void fail(const XMLElement* e, const char* attr, const std::string& message) {
    SourceLocation where{name_, e ? e->GetLineNum() : 0, 0};
    if (e && where.line > 0) {
      size_t pos = 0;
      for (int l = 1; l < where.line && pos < bytes_.size(); ++l) {
        size_t nl = bytes_.find('\n', pos);
        pos = nl == std::string_view::npos ? bytes_.size() : nl + 1;
      }
      size_t end = bytes_.find('\n', pos);
      std::string_view line = bytes_.substr(pos, end == std::string_view::npos ? end : end - pos);
      size_t col = std::string_view::npos;
      if (attr) {
        std::string needle = std::string(attr) + "=";
        col = line.find(needle);
      }
      if (col == std::string_view::npos) col = line.find(std::string("<") + e->Name());
      if (col != std::string_view::npos) where.column = static_cast<int>(col) + 1;
    }
    throw ParseError(where, message);
  }

  void find_molecules(const XMLElement* e) {
    for (const XMLElement* c = e; c; c = nullptr) {
      if (local_name(c) == "molecule" && has_atoms(c)) {
        molecule(c);
        return;
      }
    }
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      find_molecules(c);
  }

  static bool has_atoms(const XMLElement* m) {
    for (const XMLElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement())
      if (local_name(c) == "atomArray") return true;
    return false;
  }

  static const XMLElement* child(const XMLElement* e, const char* name) {
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      if (local_name(c) == name) return c;
    return nullptr;
  }

  float number(const XMLElement* e, const char* attr, std::string_view text) {
    float v;
    if (!detail::parse_float(text, v))
      fail(e, attr,
           std::string("expected a number for ") + attr + ", found '" + std::string(text) + "'");
    return v;
  }

  float coordinate(const XMLElement* e, const char* attr, std::string_view text) {
    float v = number(e, attr, text);
    if (!detail::is_coordinate(v)) fail(e, attr, detail::far_coordinate(attr, text));
    return v;
  }

  void crystal(const XMLElement* c) {
    Cell& cell = mol_.cell;
    for (const XMLElement* s = c->FirstChildElement(); s; s = s->NextSiblingElement()) {
      if (local_name(s) == "symmetry") {
        if (const char* g = attribute(s, "spaceGroup")) set_name(cell.space_group, g);
        continue;
      }
      if (local_name(s) != "scalar") continue;
      const char* title = attribute(s, "title");
      const char* ref = attribute(s, "dictRef");
      std::string_view key = title ? title : ref ? ref : "";
      size_t colon = key.find(':');
      if (colon != std::string_view::npos) key = key.substr(colon + 1);
      const char* text = s->GetText();
      float v = number(s, "scalar", text ? text : "");
      if (key == "a") cell.a = v;
      if (key == "b") cell.b = v;
      if (key == "c") cell.c = v;
      if (key == "alpha") cell.alpha = v;
      if (key == "beta") cell.beta = v;
      if (key == "gamma") cell.gamma = v;
    }
    cell.present = cell.a > 0 && cell.b > 0 && cell.c > 0;
  }

  Cart fractional_to_cartesian(const XMLElement* e, float fx, float fy, float fz) {
    const Cell& c = mol_.cell;
    if (!c.present)
      fail(e, "xFract", "expected a <crystal> with a, b, c before fractional coordinates");
    const double d2r = 3.14159265358979323846 / 180.0;
    double ca = std::cos(c.alpha * d2r), cb = std::cos(c.beta * d2r);
    double cg = std::cos(c.gamma * d2r), sg = std::sin(c.gamma * d2r);
    double v = std::sqrt(std::max(0.0, 1 - ca * ca - cb * cb - cg * cg + 2 * ca * cb * cg));
    Cart p;
    p.x = static_cast<float>(c.a * fx + c.b * cg * fy + c.c * cb * fz);
    p.y = static_cast<float>(c.b * sg * fy + c.c * (ca - cb * cg) / sg * fz);
    p.z = static_cast<float>(c.c * v / sg * fz);
    return p;
  }

  // One atom from attributes or CML 1 children. Returns its id.
  void atom(const XMLElement* e) {
    const char* id = attribute(e, "id");
    const char* element = attribute(e, "elementType");
    const char* x3 = attribute(e, "x3");
    const char* y3 = attribute(e, "y3");
    const char* z3 = attribute(e, "z3");
    const char* x2 = attribute(e, "x2");
    const char* y2 = attribute(e, "y2");
    const char* xf = attribute(e, "xFract");
    const char* yf = attribute(e, "yFract");
    const char* zf = attribute(e, "zFract");
    const char* charge = attribute(e, "formalCharge");
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const char* builtin = attribute(c, "builtin");
      if (!builtin) continue;
      std::string_view b = builtin;
      const char* text = c->GetText();
      if (b == "x3") x3 = text;
      if (b == "y3") y3 = text;
      if (b == "z3") z3 = text;
      if (b == "x2") x2 = text;
      if (b == "y2") y2 = text;
      if (b == "elementType") element = text;
      if (b == "formalCharge") charge = text;
      if (b == "xyz3") {
        auto w = words(text);
        if (w.size() != 3) fail(c, "builtin", "expected three numbers in xyz3");
        coords_.assign(w.begin(), w.end());
        x3 = nullptr;
      }
    }
    Atom a;
    if (!element) fail(e, nullptr, "expected an elementType for this atom");
    std::string_view el = detail::trim(element);
    a.element = element_from_symbol(el);
    const char* iso = attribute(e, "isotopeNumber");
    if (a.element == kHydrogen && iso && std::string_view(iso) == "2") a.element = kDeuterium;
    if (a.element == kUnknownElement && el != "Du" && el != "X" && el != "R" && el != "Dummy")
      fail(e, "elementType", "expected an element symbol, found '" + std::string(el) + "'");
    if (x3 && y3 && z3) {
      a.x = coordinate(e, "x3", x3);
      a.y = coordinate(e, "y3", y3);
      a.z = coordinate(e, "z3", z3);
    } else if (!coords_.empty()) {
      a.x = coordinate(e, "xyz3", coords_[0]);
      a.y = coordinate(e, "xyz3", coords_[1]);
      a.z = coordinate(e, "xyz3", coords_[2]);
      coords_.clear();
    } else if (xf && yf && zf) {
      Cart p = fractional_to_cartesian(e, number(e, "xFract", xf), number(e, "yFract", yf),
                                       number(e, "zFract", zf));
      a.x = p.x;
      a.y = p.y;
      a.z = p.z;
    } else if (x2 && y2) {
      a.x = coordinate(e, "x2", x2);
      a.y = coordinate(e, "y2", y2);
    } else {
      fail(e, nullptr, "expected coordinates (x3 y3 z3, x2 y2 or xFract yFract zFract)");
    }
    if (charge) {
      int q;
      if (!detail::parse_int(charge, q) || q < -127 || q > 127)
        fail(e, "formalCharge",
             "expected an integer formalCharge, found '" + std::string(charge) + "'");
      a.charge = static_cast<int8_t>(q);
    }
    add(e, a, id ? id : "");
  }

  void add(const XMLElement* e, Atom a, std::string_view id) {
    // Ours: the PDB fields.
    const char* serial = attribute(e, "serial");
    int model = molecule_number_;
    std::string_view chain, resname, segid;
    int seq = 0;
    char icode = '\0';
    if (serial) {
      int v;
      if (!detail::parse_int(serial, v)) fail(e, "sx:serial", "expected an integer sx:serial");
      serials_.push_back(v);
      if (const char* n = attribute(e, "name")) set_name(a.name, n);
      if (const char* alt = attribute(e, "altLoc")) a.altloc = alt[0];
      if (const char* occ = attribute(e, "occupancy")) a.occupancy = number(e, "occupancy", occ);
      if (const char* b = attribute(e, "b")) a.b_iso = number(e, "sx:b", b);
      if (attribute(e, "het")) a.flags |= kHetatm;
      if (attribute(e, "col13")) a.flags |= kNameColumn13;
      if (const char* r = attribute(e, "resName")) resname = r;
      if (const char* c = attribute(e, "chain")) chain = c;
      if (const char* sg = attribute(e, "segId")) {
        segid = sg;
        if (segid.size() > sizeof(Residue::segment))
          fail(e, "sx:segId", "expected an sx:segId of at most 4 characters (PDB columns 73-76)");
      }
      if (const char* s = attribute(e, "resSeq"))
        if (!detail::parse_int(s, seq)) fail(e, "sx:resSeq", "expected an integer sx:resSeq");
      if (const char* ic = attribute(e, "iCode")) icode = ic[0];
      if (const char* m = attribute(e, "model"))
        if (!detail::parse_int(m, model)) fail(e, "sx:model", "expected an integer sx:model");
      if (attribute(e, "newChain")) builder_.chain_break();
    } else {
      serials_.push_back(static_cast<int>(ordinal_in_molecule_ + 1));
      set_name(a.name, id.size() < 8 ? id : std::string_view());
      if (const char* occ = attribute(e, "occupancy")) a.occupancy = number(e, "occupancy", occ);
    }
    if (model != current_model_) {
      builder_.begin_model(model);
      current_model_ = model;
    }
    a.serial = static_cast<int32_t>(serials_.size() - 1);  // the ordinal until finish()
    ids_.emplace(std::string(id), a.serial);
    ++ordinal_in_molecule_;
    if (builder_.wanted()) builder_.add_atom(a, chain, resname, seq, icode, {}, segid);
  }

  void atom_array(const XMLElement* arr) {
    // Array form: atomID="a1 a2" elementType="C O" x3="..." (also CML 1 *Array children).
    std::vector<std::string_view> ids = words(attribute(arr, "atomID"));
    std::vector<std::string_view> el = words(attribute(arr, "elementType"));
    std::vector<std::string_view> x3 = words(attribute(arr, "x3")),
                                  y3 = words(attribute(arr, "y3")),
                                  z3 = words(attribute(arr, "z3"));
    std::vector<std::string_view> x2 = words(attribute(arr, "x2")),
                                  y2 = words(attribute(arr, "y2"));
    std::vector<std::string_view> q = words(attribute(arr, "formalCharge"));
    for (const XMLElement* c = arr->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const char* builtin = attribute(c, "builtin");
      if (!builtin) continue;
      std::string_view b = builtin;
      auto w = words(c->GetText());
      if (b == "atomId" || b == "atomID") ids = w;
      if (b == "elementType") el = w;
      if (b == "x3") x3 = w;
      if (b == "y3") y3 = w;
      if (b == "z3") z3 = w;
      if (b == "x2") x2 = w;
      if (b == "y2") y2 = w;
      if (b == "formalCharge") q = w;
    }
    if (!ids.empty() || !el.empty()) {
      size_t n = ids.size();
      auto check = [&](const std::vector<std::string_view>& v, const char* what) {
        if (!v.empty() && v.size() != n)
          fail(arr, what,
               std::string("expected ") + std::to_string(n) + " values in " + what + ", found " +
                   std::to_string(v.size()));
      };
      check(el, "elementType");
      check(x3, "x3");
      check(y3, "y3");
      check(z3, "z3");
      check(x2, "x2");
      check(y2, "y2");
      check(q, "formalCharge");
      if (el.size() != n) fail(arr, "elementType", "expected an elementType array");
      bool three = !x3.empty() && !y3.empty() && !z3.empty();
      if (!three && (x2.empty() || y2.empty()))
        fail(arr, nullptr, "expected x3 y3 z3 (or x2 y2) arrays");
      for (size_t i = 0; i < n; ++i) {
        Atom a;
        a.element = element_from_symbol(el[i]);
        if (a.element == kUnknownElement && el[i] != "Du" && el[i] != "X" && el[i] != "R")
          fail(arr, "elementType",
               "expected an element symbol, found '" + std::string(el[i]) + "'");
        a.x = coordinate(arr, "x3", three ? x3[i] : x2[i]);
        a.y = coordinate(arr, "y3", three ? y3[i] : y2[i]);
        a.z = three ? coordinate(arr, "z3", z3[i]) : 0;
        if (!q.empty()) {
          int v;
          if (!detail::parse_int(q[i], v)) fail(arr, "formalCharge", "expected integer charges");
          a.charge = static_cast<int8_t>(v);
        }
        add(arr, a, ids[i]);
      }
    }
    for (const XMLElement* c = arr->FirstChildElement(); c; c = c->NextSiblingElement())
      if (local_name(c) == "atom") atom(c);
  }

  int32_t lookup(const XMLElement* e, const char* attr, std::string_view id) {
    auto it = ids_.find(std::string(id));
    if (it == ids_.end())
      fail(e, attr, "expected the id of an atom of this molecule, found '" + std::string(id) + "'");
    return it->second;
  }

  static BondOrder parse_order(std::string_view o) {
    o = detail::trim(o);
    if (o == "2" || o == "D" || o == "d") return BondOrder::Double;
    if (o == "3" || o == "T" || o == "t") return BondOrder::Triple;
    if (o == "A" || o == "a" || o == "5" || o == "1.5") return BondOrder::Aromatic;
    return BondOrder::Single;
  }

  void bond(const XMLElement* e) {
    // "atomsRefs2" is a misspelling found in EBI's component CML files.
    const char* refs_attr = attribute(e, "atomRefs2");
    if (!refs_attr) refs_attr = attribute(e, "atomsRefs2");
    std::vector<std::string_view> refs = words(refs_attr);
    const char* order = attribute(e, "order");
    if (refs.empty()) {
      for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const char* builtin = attribute(c, "builtin");
        if (!builtin) continue;
        if (std::string_view(builtin) == "atomRef" || std::string_view(builtin) == "atomRefs2") {
          for (std::string_view w : words(c->GetText())) refs.push_back(w);
        }
        if (std::string_view(builtin) == "order") order = c->GetText();
      }
    }
    if (refs.size() != 2) fail(e, "atomRefs2", "expected two atom references for this bond");
    detail::PendingBond p{lookup(e, "atomRefs2", refs[0]), lookup(e, "atomRefs2", refs[1]),
                          BondSource::File, parse_order(order ? order : "1")};
    if (const char* src = attribute(e, "source")) {
      std::string_view s = src;
      for (int k = 0; k < 5; ++k)
        if (s == bond_source_name(static_cast<BondSource>(k)))
          p.source = static_cast<BondSource>(k);
    }
    pending_.push_back(p);
  }

  void bond_array(const XMLElement* arr) {
    std::vector<std::string_view> r1 = words(attribute(arr, "atomRef1"));
    std::vector<std::string_view> r2 = words(attribute(arr, "atomRef2"));
    std::vector<std::string_view> order = words(attribute(arr, "order"));
    if (r1.size() != r2.size())
      fail(arr, "atomRef2", "expected as many atomRef2 as atomRef1 values");
    for (size_t i = 0; i < r1.size(); ++i)
      pending_.push_back({lookup(arr, "atomRef1", r1[i]), lookup(arr, "atomRef2", r2[i]),
                          BondSource::File,
                          parse_order(i < order.size() ? order[i] : std::string_view("1"))});
    for (const XMLElement* c = arr->FirstChildElement(); c; c = c->NextSiblingElement())
      if (local_name(c) == "bond") bond(c);
  }

  // The part of a dictRef after its prefix ("sx:helix" -> "helix").
  static std::string_view dict_entry(const XMLElement* e) {
    const char* ref = attribute(e, "dictRef");
    std::string_view v = ref ? ref : "";
    size_t colon = v.find(':');
    return colon == std::string_view::npos ? v : v.substr(colon + 1);
  }

  // Our list of the file's helices and strands (written by write_cml) into
  // Molecule::secondary_ranges; properties of other kinds are read past.
  void secondary(const XMLElement* list) {
    for (const XMLElement* p = list->FirstChildElement(); p; p = p->NextSiblingElement()) {
      if (local_name(p) != "property") continue;
      std::string_view kind = dict_entry(p);
      if (kind != "helix" && kind != "strand") continue;
      SecondaryRange g;
      g.strand = kind == "strand";
      auto name = [&](const char* attr, char(&out)[8], const char* fallback) {
        const char* v = attribute(p, attr);
        if (!v) v = fallback ? attribute(p, fallback) : nullptr;
        if (!v || !*v || std::strlen(v) > 7)
          fail(p, attr, std::string("expected an sx:") + attr + " of 1 to 7 characters");
        set_name(out, v);
      };
      auto seq = [&](const char* attr) {
        int v = 0;
        const char* t = attribute(p, attr);
        if (!t || !detail::parse_int(t, v))
          fail(p, attr, std::string("expected an integer sx:") + attr);
        return static_cast<int32_t>(v);
      };
      auto icode = [&](const char* attr) {
        const char* t = attribute(p, attr);
        if (!t) return '\0';
        if (std::strlen(t) != 1) fail(p, attr, std::string("expected a one-character sx:") + attr);
        return t[0];
      };
      name("chain", g.chain, nullptr);
      name("endChain", g.end_chain, "chain");
      g.seqnum = seq("resSeq");
      g.end_seqnum = seq("endResSeq");
      g.icode = icode("iCode");
      g.end_icode = icode("endICode");
      if (const char* c = attribute(p, "helixClass")) {
        int v = 0;
        if (!detail::parse_int(c, v) || v < 0 || v > 10)
          fail(p, "helixClass", "expected an sx:helixClass of 1 to 10 (the PDB's classes)");
        g.helix_class = static_cast<uint8_t>(v);
      }
      mol_.secondary_ranges.push_back(g);
    }
  }

  void molecule(const XMLElement* m) {
    ++molecules_;
    molecule_number_ = molecules_;
    ids_.clear();
    ordinal_in_molecule_ = 0;
    if (molecules_ == 1) {
      if (const char* t = attribute(m, "title")) mol_.title = t;
      if (const char* id = attribute(m, "idCode")) mol_.id_code = id;
    }
    if (const XMLElement* c = child(m, "crystal")) crystal(c);
    if (molecules_ == 1)
      for (const XMLElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement())
        if (local_name(c) == "propertyList" && dict_entry(c) == "secondaryStructure") secondary(c);
    const size_t first_record = mol_.kept.size();
    if (const XMLElement* rec = child(m, "records")) {
      for (const XMLElement* r = rec->FirstChildElement(); r; r = r->NextSiblingElement()) {
        KeptRecord k;
        const char* text = r->GetText();
        std::string_view line = text ? text : "";
        k.offset = static_cast<uint32_t>(mol_.kept_text.size());
        k.length = static_cast<uint32_t>(line.size());
        int at = 0;
        if (const char* v = attribute(r, "at")) detail::parse_int(v, at);
        if (at < 0) fail(r, "at", "expected the number of atoms before the record, 0 or more");
        k.atoms_before = static_cast<uint32_t>(at);
        mol_.kept_text.append(line);
        mol_.kept.push_back(k);
      }
    }
    for (const XMLElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement())
      if (local_name(c) == "atomArray") atom_array(c);
    // A record placed past the atoms read so far names atoms that do not exist.
    if (const XMLElement* rec = child(m, "records")) {
      const XMLElement* r = rec->FirstChildElement();
      for (size_t i = first_record; i < mol_.kept.size() && r; ++i, r = r->NextSiblingElement())
        if (mol_.kept[i].atoms_before > mol_.atoms.size())
          fail(r, "at",
               "a record after atom " + std::to_string(mol_.kept[i].atoms_before) + ", but only " +
                   std::to_string(mol_.atoms.size()) + " atoms precede it");
    }
    for (const XMLElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement())
      if (local_name(c) == "bondArray") bond_array(c);
  }

  std::string_view bytes_;
  const std::string& name_;
  Molecule& mol_;
  detail::Builder builder_;
  std::vector<detail::PendingBond> pending_;
  std::vector<int32_t> serials_;  // by ordinal: the serial to restore
  std::unordered_map<std::string, int32_t> ids_;
  std::vector<std::string_view> coords_;
  int molecules_ = 0;
  int molecule_number_ = 0;
  int current_model_ = INT32_MIN;
  size_t ordinal_in_molecule_ = 0;
};

}  // namespace

Molecule read_cml(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  Molecule mol;
  mol.name = name;
  mol.format = Format::Cml;
  CmlReader(bytes, name, options, mol).run();
  return mol;
}

}  // namespace sx3d::chem
