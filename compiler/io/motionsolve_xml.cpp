#include "io/motionsolve_xml.hpp"

#include <expat.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <new>
#include <optional>

#include "io/number_token.hpp"
#include "io/plant_elements.hpp"
#include "support/ascii.hpp"
#include "support/errors.hpp"

namespace rtmor {
namespace {

struct Variable {
  std::string label;
  SourceLocation where;
};

struct Plant {
  long id = 0;
  std::string label;
  std::vector<long> variable_ids;
  SourceLocation where;
};

// What the element handler collects. Expat is C: an exception must not cross its stack, so the
// handler records the first error here and stops the parser; read_motionsolve_xml throws it.
struct Collected {
  XML_Parser parser = nullptr;
  const std::string* file = nullptr;
  std::map<long, Variable> variables;
  std::vector<Plant> inputs, outputs;
  long linear_pinput = 0, linear_poutput = 0;
  std::optional<InputError> error;

  SourceLocation here() const {
    return {*file, static_cast<long>(XML_GetCurrentLineNumber(parser)),
            static_cast<long>(XML_GetCurrentColumnNumber(parser)) + 1};
  }
  void fail(std::string message) {
    if (!error)
      error.emplace(here(), std::move(message));
    XML_StopParser(parser, XML_FALSE);
  }
};

const char* attribute(const XML_Char** attributes, const char* name) {
  for (int i = 0; attributes[i] != nullptr; i += 2) {
    if (std::strcmp(attributes[i], name) == 0)
      return attributes[i + 1];
  }
  return nullptr;
}

// An id attribute: a whole number >= 1.
std::optional<long> parse_id(const char* text) {
  const auto id = parse_integer_token(trim_blanks(text));
  if (!id || *id < 1 || *id > 1000000000)
    return std::nullopt;
  return static_cast<long>(*id);
}

// `variable_id_list`: ids separated by commas and/or white space.
std::optional<std::vector<long>> parse_id_list(std::string_view text) {
  std::vector<long> ids;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && text[end] != ',' && !is_blank(text[end]) && text[end] != '\n' &&
           text[end] != '\r')
      ++end;
    const std::string word(text.substr(i, end - i));
    const auto id = parse_id(word.c_str());
    if (!id)
      return std::nullopt;
    ids.push_back(*id);
    i = end;
  }
  return ids;
}

void read_plant(Collected& c, const char* element, const XML_Char** attributes,
                std::vector<Plant>& into) {
  Plant plant;
  plant.where = c.here();
  const char* id = attribute(attributes, "id");
  const auto parsed_id = id ? parse_id(id) : std::nullopt;
  if (!parsed_id)
    return c.fail(fmt::format("<{}> needs id = a whole number >= 1", element));
  plant.id = *parsed_id;
  if (const char* label = attribute(attributes, "label"))
    plant.label = label;
  const char* list = attribute(attributes, "variable_id_list");
  if (list == nullptr)
    return c.fail(fmt::format("<{} id=\"{}\"> has no variable_id_list", element, plant.id));
  const auto ids = parse_id_list(list);
  if (!ids || ids->empty()) {
    return c.fail(
        fmt::format("<{} id=\"{}\">: variable_id_list=\"{}\"; expected Reference_Variable "
                    "ids (whole numbers >= 1) separated by commas",
                    element, plant.id, list));
  }
  plant.variable_ids = *ids;
  const char* count = attribute(attributes, "num_element");
  if (count == nullptr)
    count = attribute(attributes, "num_variable");
  if (count != nullptr) {
    const auto n = parse_integer_token(trim_blanks(count));
    if (!n || *n != static_cast<long long>(ids->size())) {
      return c.fail(fmt::format("<{} id=\"{}\"> says {} elements but variable_id_list has {}",
                                element, plant.id, count, ids->size()));
    }
  }
  into.push_back(std::move(plant));
}

void XMLCALL on_start(void* user, const XML_Char* name, const XML_Char** attributes) {
  auto& c = *static_cast<Collected*>(user);
  if (std::strcmp(name, "Reference_Variable") == 0) {
    const char* id = attribute(attributes, "id");
    const auto parsed = id ? parse_id(id) : std::nullopt;
    if (!parsed)
      return c.fail("<Reference_Variable> needs id = a whole number >= 1");
    Variable v;
    v.where = c.here();
    if (const char* label = attribute(attributes, "label"))
      v.label = label;
    const auto [it, inserted] = c.variables.emplace(*parsed, v);
    if (!inserted) {
      return c.fail(fmt::format("Reference_Variable id=\"{}\" is defined twice (lines {} and {})",
                                *parsed, it->second.where.line, v.where.line));
    }
  } else if (std::strcmp(name, "Control_PlantInput") == 0) {
    read_plant(c, name, attributes, c.inputs);
  } else if (std::strcmp(name, "Control_PlantOutput") == 0) {
    read_plant(c, name, attributes, c.outputs);
  } else if (std::strcmp(name, "Param_Linear") == 0) {
    for (auto [key, into] :
         {std::pair{"pinput_id", &c.linear_pinput}, std::pair{"poutput_id", &c.linear_poutput}}) {
      if (const char* value = attribute(attributes, key)) {
        const auto id = parse_id(value);
        if (!id)
          return c.fail(
              fmt::format("<Param_Linear> {}=\"{}\"; expected a whole number >= 1", key, value));
        *into = *id;
      }
    }
  }
}

}  // namespace

bool is_xml_document(std::string_view text) {
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
      continue;
    return c == '<';
  }
  return false;
}

SourceContent read_motionsolve_xml(std::string_view text, const std::string& file,
                                   const ReaderOptions& options, Diagnostics* diagnostics) {
  Collected c;
  c.file = &file;
  const XML_Parser parser = XML_ParserCreate(nullptr);
  if (parser == nullptr)
    throw std::bad_alloc();
  c.parser = parser;
  XML_SetUserData(parser, &c);
  XML_SetStartElementHandler(parser, on_start);
  // Expat takes an int length: feed very large files in pieces.
  constexpr std::size_t kPiece = std::size_t{1} << 30;
  std::size_t done = 0;
  do {
    const std::size_t piece = std::min(kPiece, text.size() - done);
    const bool last = done + piece == text.size();
    if (XML_Parse(parser, text.data() + done, static_cast<int>(piece), last ? 1 : 0) !=
        XML_STATUS_OK) {
      if (!c.error) {
        c.error.emplace(c.here(), fmt::format("not well-formed XML: {}",
                                              XML_ErrorString(XML_GetErrorCode(parser))));
      }
      break;
    }
    done += piece;
  } while (done < text.size());
  XML_ParserFree(parser);
  if (c.error)
    throw *c.error;

  SourceContent content;
  content.format = "motionsolve-xml";
  content.file = file;
  const auto names_of = [&](const std::vector<Plant>& plants, long wanted_id, const char* element,
                            const char* option) {
    std::vector<PlantElement> elements;
    for (const auto& p : plants) {
      elements.push_back(
          {p.id, p.label,
           fmt::format("{} id=\"{}\" '{}' (line {})", element, p.id, p.label, p.where.line),
           p.where.line});
    }
    std::vector<std::string> names;
    const auto chosen = choose_plant_element(elements, wanted_id, {},
                                             fmt::format("{} elements", element), option, file);
    if (!chosen)
      return names;
    const Plant& plant = plants[*chosen];
    for (long id : plant.variable_ids) {
      const auto it = c.variables.find(id);
      if (it == c.variables.end()) {
        throw InputError(plant.where,
                         fmt::format("{} id=\"{}\" lists Reference_Variable {}, which the file "
                                     "does not define",
                                     element, plant.id, id));
      }
      if (it->second.label.empty()) {
        warn(diagnostics, it->second.where,
             fmt::format("Reference_Variable id=\"{}\" has no label; named VARIABLE_{}", id, id));
        names.push_back(fmt::format("VARIABLE_{}", id));
      } else {
        names.push_back(it->second.label);
      }
    }
    return names;
  };
  content.input_names =
      names_of(c.inputs, options.pinput_id > 0 ? options.pinput_id : c.linear_pinput,
               "Control_PlantInput", "pinput_id");
  content.output_names =
      names_of(c.outputs, options.poutput_id > 0 ? options.poutput_id : c.linear_poutput,
               "Control_PlantOutput", "poutput_id");
  if (c.inputs.empty() && c.outputs.empty()) {
    warn(diagnostics, {file},
         "no Control_PlantInput or Control_PlantOutput elements: this XML names no plant signals");
  }
  return content;
}

}  // namespace rtmor
