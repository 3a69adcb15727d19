// The element table (data in one array, indexed by ElementId) and the shader classes.
#include "chem/elements.h"

namespace sx3d::chem {
namespace {

// symbol, name, atomic number, covalent radius, vdW radius, Pauling EN, Jmol CPK colour.
// Sources in elements.h. Index 0 is the unknown element (CPK "other" deep pink), 119 is D.
const ElementInfo kElements[kElementCount] = {
    {"X", "Unknown", 0, 1.50f, 2.00f, 0.0f, {1.000f, 0.078f, 0.576f}},
    {"H", "Hydrogen", 1, 0.31f, 1.10f, 2.2f, {1.000f, 1.000f, 1.000f}},
    {"He", "Helium", 2, 0.28f, 1.40f, 0.0f, {0.851f, 1.000f, 1.000f}},
    {"Li", "Lithium", 3, 1.28f, 1.82f, 0.98f, {0.800f, 0.502f, 1.000f}},
    {"Be", "Beryllium", 4, 0.96f, 1.53f, 1.57f, {0.761f, 1.000f, 0.000f}},
    {"B", "Boron", 5, 0.84f, 1.92f, 2.04f, {1.000f, 0.710f, 0.710f}},
    {"C", "Carbon", 6, 0.76f, 1.70f, 2.55f, {0.565f, 0.565f, 0.565f}},
    {"N", "Nitrogen", 7, 0.71f, 1.55f, 3.04f, {0.188f, 0.314f, 0.973f}},
    {"O", "Oxygen", 8, 0.66f, 1.52f, 3.44f, {1.000f, 0.051f, 0.051f}},
    {"F", "Fluorine", 9, 0.57f, 1.47f, 3.98f, {0.565f, 0.878f, 0.314f}},
    {"Ne", "Neon", 10, 0.58f, 1.54f, 0.0f, {0.702f, 0.890f, 0.961f}},
    {"Na", "Sodium", 11, 1.66f, 2.27f, 0.93f, {0.671f, 0.361f, 0.949f}},
    {"Mg", "Magnesium", 12, 1.41f, 1.73f, 1.31f, {0.541f, 1.000f, 0.000f}},
    {"Al", "Aluminium", 13, 1.21f, 1.84f, 1.61f, {0.749f, 0.651f, 0.651f}},
    {"Si", "Silicon", 14, 1.11f, 2.10f, 1.9f, {0.941f, 0.784f, 0.627f}},
    {"P", "Phosphorus", 15, 1.07f, 1.80f, 2.19f, {1.000f, 0.502f, 0.000f}},
    {"S", "Sulfur", 16, 1.05f, 1.80f, 2.58f, {1.000f, 1.000f, 0.188f}},
    {"Cl", "Chlorine", 17, 1.02f, 1.75f, 3.16f, {0.122f, 0.941f, 0.122f}},
    {"Ar", "Argon", 18, 1.06f, 1.88f, 0.0f, {0.502f, 0.820f, 0.890f}},
    {"K", "Potassium", 19, 2.03f, 2.75f, 0.82f, {0.561f, 0.251f, 0.831f}},
    {"Ca", "Calcium", 20, 1.76f, 2.31f, 1.0f, {0.239f, 1.000f, 0.000f}},
    {"Sc", "Scandium", 21, 1.70f, 2.00f, 1.36f, {0.902f, 0.902f, 0.902f}},
    {"Ti", "Titanium", 22, 1.60f, 2.00f, 1.54f, {0.749f, 0.761f, 0.780f}},
    {"V", "Vanadium", 23, 1.53f, 2.00f, 1.63f, {0.651f, 0.651f, 0.671f}},
    {"Cr", "Chromium", 24, 1.39f, 2.00f, 1.66f, {0.541f, 0.600f, 0.780f}},
    {"Mn", "Manganese", 25, 1.39f, 2.00f, 1.55f, {0.612f, 0.478f, 0.780f}},
    {"Fe", "Iron", 26, 1.32f, 2.00f, 1.83f, {0.878f, 0.400f, 0.200f}},
    {"Co", "Cobalt", 27, 1.26f, 2.00f, 1.88f, {0.941f, 0.565f, 0.627f}},
    {"Ni", "Nickel", 28, 1.24f, 1.63f, 1.91f, {0.314f, 0.816f, 0.314f}},
    {"Cu", "Copper", 29, 1.32f, 1.40f, 1.9f, {0.784f, 0.502f, 0.200f}},
    {"Zn", "Zinc", 30, 1.22f, 1.39f, 1.65f, {0.490f, 0.502f, 0.690f}},
    {"Ga", "Gallium", 31, 1.22f, 1.87f, 1.81f, {0.761f, 0.561f, 0.561f}},
    {"Ge", "Germanium", 32, 1.20f, 2.11f, 2.01f, {0.400f, 0.561f, 0.561f}},
    {"As", "Arsenic", 33, 1.19f, 1.85f, 2.18f, {0.741f, 0.502f, 0.890f}},
    {"Se", "Selenium", 34, 1.20f, 1.90f, 2.55f, {1.000f, 0.631f, 0.000f}},
    {"Br", "Bromine", 35, 1.20f, 1.85f, 2.96f, {0.651f, 0.161f, 0.161f}},
    {"Kr", "Krypton", 36, 1.16f, 2.02f, 3.0f, {0.361f, 0.722f, 0.820f}},
    {"Rb", "Rubidium", 37, 2.20f, 3.03f, 0.82f, {0.439f, 0.180f, 0.690f}},
    {"Sr", "Strontium", 38, 1.95f, 2.49f, 0.95f, {0.000f, 1.000f, 0.000f}},
    {"Y", "Yttrium", 39, 1.90f, 2.00f, 1.22f, {0.580f, 1.000f, 1.000f}},
    {"Zr", "Zirconium", 40, 1.75f, 2.00f, 1.33f, {0.580f, 0.878f, 0.878f}},
    {"Nb", "Niobium", 41, 1.64f, 2.00f, 1.6f, {0.451f, 0.761f, 0.788f}},
    {"Mo", "Molybdenum", 42, 1.54f, 2.00f, 2.16f, {0.329f, 0.710f, 0.710f}},
    {"Tc", "Technetium", 43, 1.47f, 2.00f, 1.9f, {0.231f, 0.620f, 0.620f}},
    {"Ru", "Ruthenium", 44, 1.46f, 2.00f, 2.2f, {0.141f, 0.561f, 0.561f}},
    {"Rh", "Rhodium", 45, 1.42f, 2.00f, 2.28f, {0.039f, 0.490f, 0.549f}},
    {"Pd", "Palladium", 46, 1.39f, 1.63f, 2.2f, {0.000f, 0.412f, 0.522f}},
    {"Ag", "Silver", 47, 1.45f, 1.72f, 1.93f, {0.753f, 0.753f, 0.753f}},
    {"Cd", "Cadmium", 48, 1.44f, 1.58f, 1.69f, {1.000f, 0.851f, 0.561f}},
    {"In", "Indium", 49, 1.42f, 1.93f, 1.78f, {0.651f, 0.459f, 0.451f}},
    {"Sn", "Tin", 50, 1.39f, 2.17f, 1.96f, {0.400f, 0.502f, 0.502f}},
    {"Sb", "Antimony", 51, 1.39f, 2.06f, 2.05f, {0.620f, 0.388f, 0.710f}},
    {"Te", "Tellurium", 52, 1.38f, 2.06f, 2.1f, {0.831f, 0.478f, 0.000f}},
    {"I", "Iodine", 53, 1.39f, 1.98f, 2.66f, {0.580f, 0.000f, 0.580f}},
    {"Xe", "Xenon", 54, 1.40f, 2.16f, 2.6f, {0.259f, 0.620f, 0.690f}},
    {"Cs", "Caesium", 55, 2.44f, 3.43f, 0.79f, {0.341f, 0.090f, 0.561f}},
    {"Ba", "Barium", 56, 2.15f, 2.68f, 0.89f, {0.000f, 0.788f, 0.000f}},
    {"La", "Lanthanum", 57, 2.07f, 2.00f, 1.1f, {0.439f, 0.831f, 1.000f}},
    {"Ce", "Cerium", 58, 2.04f, 2.00f, 1.12f, {1.000f, 1.000f, 0.780f}},
    {"Pr", "Praseodymium", 59, 2.03f, 2.00f, 1.13f, {0.851f, 1.000f, 0.780f}},
    {"Nd", "Neodymium", 60, 2.01f, 2.00f, 1.14f, {0.780f, 1.000f, 0.780f}},
    {"Pm", "Promethium", 61, 1.99f, 2.00f, 1.13f, {0.639f, 1.000f, 0.780f}},
    {"Sm", "Samarium", 62, 1.98f, 2.00f, 1.17f, {0.561f, 1.000f, 0.780f}},
    {"Eu", "Europium", 63, 1.98f, 2.00f, 1.2f, {0.380f, 1.000f, 0.780f}},
    {"Gd", "Gadolinium", 64, 1.96f, 2.00f, 1.2f, {0.271f, 1.000f, 0.780f}},
    {"Tb", "Terbium", 65, 1.94f, 2.00f, 1.1f, {0.188f, 1.000f, 0.780f}},
    {"Dy", "Dysprosium", 66, 1.92f, 2.00f, 1.22f, {0.122f, 1.000f, 0.780f}},
    {"Ho", "Holmium", 67, 1.92f, 2.00f, 1.23f, {0.000f, 1.000f, 0.612f}},
    {"Er", "Erbium", 68, 1.89f, 2.00f, 1.24f, {0.000f, 0.902f, 0.459f}},
    {"Tm", "Thulium", 69, 1.90f, 2.00f, 1.25f, {0.000f, 0.831f, 0.322f}},
    {"Yb", "Ytterbium", 70, 1.87f, 2.00f, 1.1f, {0.000f, 0.749f, 0.220f}},
    {"Lu", "Lutetium", 71, 1.87f, 2.00f, 1.27f, {0.000f, 0.671f, 0.141f}},
    {"Hf", "Hafnium", 72, 1.75f, 2.00f, 1.3f, {0.302f, 0.761f, 1.000f}},
    {"Ta", "Tantalum", 73, 1.70f, 2.00f, 1.5f, {0.302f, 0.651f, 1.000f}},
    {"W", "Tungsten", 74, 1.62f, 2.00f, 2.36f, {0.129f, 0.580f, 0.839f}},
    {"Re", "Rhenium", 75, 1.51f, 2.00f, 1.9f, {0.149f, 0.490f, 0.671f}},
    {"Os", "Osmium", 76, 1.44f, 2.00f, 2.2f, {0.149f, 0.400f, 0.588f}},
    {"Ir", "Iridium", 77, 1.41f, 2.00f, 2.2f, {0.090f, 0.329f, 0.529f}},
    {"Pt", "Platinum", 78, 1.36f, 1.75f, 2.28f, {0.816f, 0.816f, 0.878f}},
    {"Au", "Gold", 79, 1.36f, 1.66f, 2.54f, {1.000f, 0.820f, 0.137f}},
    {"Hg", "Mercury", 80, 1.32f, 1.55f, 2.0f, {0.722f, 0.722f, 0.816f}},
    {"Tl", "Thallium", 81, 1.45f, 1.96f, 1.62f, {0.651f, 0.329f, 0.302f}},
    {"Pb", "Lead", 82, 1.46f, 2.02f, 2.33f, {0.341f, 0.349f, 0.380f}},
    {"Bi", "Bismuth", 83, 1.48f, 2.07f, 2.02f, {0.620f, 0.310f, 0.710f}},
    {"Po", "Polonium", 84, 1.40f, 1.97f, 2.0f, {0.671f, 0.361f, 0.000f}},
    {"At", "Astatine", 85, 1.50f, 2.02f, 2.2f, {0.459f, 0.310f, 0.271f}},
    {"Rn", "Radon", 86, 1.50f, 2.20f, 0.0f, {0.259f, 0.510f, 0.588f}},
    {"Fr", "Francium", 87, 2.60f, 3.48f, 0.7f, {0.259f, 0.000f, 0.400f}},
    {"Ra", "Radium", 88, 2.21f, 2.83f, 0.9f, {0.000f, 0.490f, 0.000f}},
    {"Ac", "Actinium", 89, 2.15f, 2.00f, 1.1f, {0.439f, 0.671f, 0.980f}},
    {"Th", "Thorium", 90, 2.06f, 2.00f, 1.3f, {0.000f, 0.729f, 1.000f}},
    {"Pa", "Protactinium", 91, 2.00f, 2.00f, 1.5f, {0.000f, 0.631f, 1.000f}},
    {"U", "Uranium", 92, 1.96f, 1.86f, 1.38f, {0.000f, 0.561f, 1.000f}},
    {"Np", "Neptunium", 93, 1.90f, 2.00f, 1.36f, {0.000f, 0.502f, 1.000f}},
    {"Pu", "Plutonium", 94, 1.87f, 2.00f, 1.28f, {0.000f, 0.420f, 1.000f}},
    {"Am", "Americium", 95, 1.80f, 2.00f, 1.3f, {0.329f, 0.361f, 0.949f}},
    {"Cm", "Curium", 96, 1.69f, 2.00f, 1.3f, {0.471f, 0.361f, 0.890f}},
    {"Bk", "Berkelium", 97, 1.60f, 2.00f, 1.3f, {0.541f, 0.310f, 0.890f}},
    {"Cf", "Californium", 98, 1.60f, 2.00f, 1.3f, {0.631f, 0.212f, 0.831f}},
    {"Es", "Einsteinium", 99, 1.60f, 2.00f, 1.3f, {0.702f, 0.122f, 0.831f}},
    {"Fm", "Fermium", 100, 1.60f, 2.00f, 1.3f, {0.702f, 0.122f, 0.729f}},
    {"Md", "Mendelevium", 101, 1.60f, 2.00f, 1.3f, {0.702f, 0.051f, 0.651f}},
    {"No", "Nobelium", 102, 1.60f, 2.00f, 1.3f, {0.741f, 0.051f, 0.529f}},
    {"Lr", "Lawrencium", 103, 1.60f, 2.00f, 1.3f, {0.780f, 0.000f, 0.400f}},
    {"Rf", "Rutherfordium", 104, 1.60f, 2.00f, 0.0f, {0.800f, 0.000f, 0.349f}},
    {"Db", "Dubnium", 105, 1.60f, 2.00f, 0.0f, {0.820f, 0.000f, 0.310f}},
    {"Sg", "Seaborgium", 106, 1.60f, 2.00f, 0.0f, {0.851f, 0.000f, 0.271f}},
    {"Bh", "Bohrium", 107, 1.60f, 2.00f, 0.0f, {0.878f, 0.000f, 0.220f}},
    {"Hs", "Hassium", 108, 1.60f, 2.00f, 0.0f, {0.902f, 0.000f, 0.180f}},
    {"Mt", "Meitnerium", 109, 1.60f, 2.00f, 0.0f, {0.922f, 0.000f, 0.149f}},
    {"Ds", "Darmstadtium", 110, 1.60f, 2.00f, 0.0f, {1.000f, 0.078f, 0.576f}},
    {"Rg", "Roentgenium", 111, 1.60f, 2.00f, 0.0f, {1.000f, 0.078f, 0.576f}},
    {"Cn", "Copernicium", 112, 1.60f, 2.00f, 0.0f, {1.000f, 0.078f, 0.576f}},
    {"Nh", "Nihonium", 113, 1.60f, 2.00f, 0.0f, {1.000f, 0.078f, 0.576f}},
    {"Fl", "Flerovium", 114, 1.60f, 2.00f, 0.0f, {1.000f, 0.078f, 0.576f}},
    {"Mc", "Moscovium", 115, 1.60f, 2.00f, 0.0f, {1.000f, 0.078f, 0.576f}},
    {"Lv", "Livermorium", 116, 1.60f, 2.00f, 0.0f, {1.000f, 0.078f, 0.576f}},
    {"Ts", "Tennessine", 117, 1.60f, 2.00f, 0.0f, {1.000f, 0.078f, 0.576f}},
    {"Og", "Oganesson", 118, 1.60f, 2.00f, 0.0f, {1.000f, 0.078f, 0.576f}},
    {"D", "Deuterium", 1, 0.31f, 1.10f, 2.2f, {1.000f, 1.000f, 0.753f}},
};

// Table 4-1 of the dissertation (Os Ns Cs Hs Ss Ps Xs columns, R G B rows), in our order.
const ElementClassInfo kClasses[kElementClassCount] = {
    {"Carbon", "Cs", {0.5f, 0.5f, 0.5f}},      {"Nitrogen", "Ns", {0.6f, 0.6f, 1.0f}},
    {"Oxygen", "Os", {1.0f, 0.0f, 0.0f}},      {"Hydrogen", "Hs", {0.9f, 0.9f, 0.9f}},
    {"Phosphorus", "Ps", {1.0f, 0.65f, 0.0f}}, {"Sulphur", "Ss", {1.0f, 0.8f, 0.2f}},
    {"Other", "Xs", {0.0f, 1.0f, 0.0f}},
};

char upper(char c) {
  return c >= 'a' && c <= 'z' ? static_cast<char>(c - 32) : c;
}

}  // namespace

const ElementInfo& element_info(ElementId id) {
  return kElements[id < kElementCount ? id : kUnknownElement];
}

namespace {

// Symbol -> id for one or two letters, built once: index (first letter)*27 + second letter
// (0 when none), letters A..Z as 1..26. Readers call this for every atom.
struct SymbolIndex {
  ElementId ids[27 * 27] = {};
  SymbolIndex() {
    for (int i = 1; i < kElementCount; ++i) {
      const char* sym = kElements[i].symbol;
      int a = upper(sym[0]) - 'A' + 1;
      int b = sym[1] ? upper(sym[1]) - 'A' + 1 : 0;
      ids[a * 27 + b] = static_cast<ElementId>(i);
    }
  }
};

int letter(char c) {
  c = upper(c);
  return c >= 'A' && c <= 'Z' ? c - 'A' + 1 : -1;
}

}  // namespace

ElementId element_from_symbol(std::string_view s) {
  static const SymbolIndex index;
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  if (s.empty() || s.size() > 2) return kUnknownElement;
  int a = letter(s[0]);
  int b = s.size() == 2 ? letter(s[1]) : 0;
  if (a < 0 || b < 0) return kUnknownElement;
  return index.ids[a * 27 + b];
}

ElementClass element_class(ElementId id) {
  switch (id) {
    case kCarbon:
      return ElementClass::Carbon;
    case kNitrogen:
      return ElementClass::Nitrogen;
    case kOxygen:
      return ElementClass::Oxygen;
    case kHydrogen:
    case kDeuterium:
      return ElementClass::Hydrogen;
    case kPhosphorus:
      return ElementClass::Phosphorus;
    case kSulfur:
      return ElementClass::Sulphur;
    default:
      return ElementClass::Other;
  }
}

const ElementClassInfo& element_class_info(ElementClass c) {
  return kClasses[static_cast<int>(c) < kElementClassCount ? static_cast<int>(c) : 6];
}

}  // namespace sx3d::chem
