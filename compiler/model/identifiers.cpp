#include "model/identifiers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <span>

#include "support/ascii.hpp"
#include "support/utf8.hpp"

namespace rtmor {
namespace {

using Words = std::span<const std::string_view>;

// C++20 keywords ([lex.key], table 5), including those C++17 does not have yet (char8_t,
// concept, consteval, constinit, co_*, requires): a header may be compiled as C++20.
constexpr std::string_view kCppKeywords[] = {
    "alignas",       "alignof",     "asm",       "auto",      "bool",         "break",
    "case",          "catch",       "char",      "char8_t",   "char16_t",     "char32_t",
    "class",         "concept",     "const",     "consteval", "constexpr",    "constinit",
    "const_cast",    "continue",    "co_await",  "co_return", "co_yield",     "decltype",
    "default",       "delete",      "do",        "double",    "dynamic_cast", "else",
    "enum",          "explicit",    "export",    "extern",    "false",        "float",
    "for",           "friend",      "goto",      "if",        "inline",       "int",
    "long",          "mutable",     "namespace", "new",       "noexcept",     "nullptr",
    "operator",      "private",     "protected", "public",    "register",     "reinterpret_cast",
    "requires",      "return",      "short",     "signed",    "sizeof",       "static",
    "static_assert", "static_cast", "struct",    "switch",    "template",     "this",
    "thread_local",  "throw",       "true",      "try",       "typedef",      "typeid",
    "typename",      "union",       "unsigned",  "using",     "virtual",      "void",
    "volatile",      "wchar_t",     "while"};

// [lex.digraph]: the alternative tokens, keywords in C++ and macros of <iso646.h> in C.
constexpr std::string_view kCppAlternativeTokens[] = {
    "and", "and_eq", "bitand", "bitor", "compl", "not", "not_eq", "or", "or_eq", "xor", "xor_eq"};

// C keywords that C++ does not have: C99 and C11 (§6.4.1), and those C23 adds.
constexpr std::string_view kCOnlyKeywords[] = {
    "restrict",      "_Alignas",   "_Alignof",   "_Atomic",        "_Bool",         "_Complex",
    "_Generic",      "_Imaginary", "_Noreturn",  "_Static_assert", "_Thread_local", "typeof",
    "typeof_unqual", "_BitInt",    "_Decimal32", "_Decimal64",     "_Decimal128"};

// Macros of the headers a rig program includes next to a generated header: object-like macros
// expand wherever the word appears (`static constexpr int NULL = 0;` does not compile after
// <cstddef>); the function-like ones of the list expand before a '(' and are commonly
// redefined. POSIX adds the errno and signal names, and the constants of <math.h>, <time.h>
// and <unistd.h> listed with them. The <stdint.h> limits follow a pattern (stdint_macro).
struct HeaderMacros {
  std::string_view header;
  Words macros;
};
constexpr std::string_view kStddef[] = {"NULL", "offsetof"};
constexpr std::string_view kStdio[] = {"EOF",      "BUFSIZ",  "FILENAME_MAX", "FOPEN_MAX",
                                       "L_tmpnam", "TMP_MAX", "SEEK_SET",     "SEEK_CUR",
                                       "SEEK_END", "stdin",   "stdout",       "stderr"};
constexpr std::string_view kStdlib[] = {"EXIT_SUCCESS", "EXIT_FAILURE", "RAND_MAX", "MB_CUR_MAX"};
constexpr std::string_view kAssert[] = {"assert"};
constexpr std::string_view kErrno[] = {
    "errno",           "E2BIG",       "EACCES",       "EADDRINUSE",   "EADDRNOTAVAIL",
    "EAFNOSUPPORT",    "EAGAIN",      "EALREADY",     "EBADF",        "EBADMSG",
    "EBUSY",           "ECANCELED",   "ECHILD",       "ECONNABORTED", "ECONNREFUSED",
    "ECONNRESET",      "EDEADLK",     "EDESTADDRREQ", "EDOM",         "EDQUOT",
    "EEXIST",          "EFAULT",      "EFBIG",        "EHOSTUNREACH", "EIDRM",
    "EILSEQ",          "EINPROGRESS", "EINTR",        "EINVAL",       "EIO",
    "EISCONN",         "EISDIR",      "ELOOP",        "EMFILE",       "EMLINK",
    "EMSGSIZE",        "EMULTIHOP",   "ENAMETOOLONG", "ENETDOWN",     "ENETRESET",
    "ENETUNREACH",     "ENFILE",      "ENOBUFS",      "ENODATA",      "ENODEV",
    "ENOENT",          "ENOEXEC",     "ENOLCK",       "ENOLINK",      "ENOMEM",
    "ENOMSG",          "ENOPROTOOPT", "ENOSPC",       "ENOSR",        "ENOSTR",
    "ENOSYS",          "ENOTCONN",    "ENOTDIR",      "ENOTEMPTY",    "ENOTRECOVERABLE",
    "ENOTSOCK",        "ENOTSUP",     "ENOTTY",       "ENXIO",        "EOPNOTSUPP",
    "EOVERFLOW",       "EOWNERDEAD",  "EPERM",        "EPIPE",        "EPROTO",
    "EPROTONOSUPPORT", "EPROTOTYPE",  "ERANGE",       "EROFS",        "ESPIPE",
    "ESRCH",           "ESTALE",      "ETIME",        "ETIMEDOUT",    "ETXTBSY",
    "EWOULDBLOCK",     "EXDEV"};
constexpr std::string_view kSignal[] = {
    "SIGABRT", "SIGALRM",   "SIGBUS",  "SIGCHLD", "SIGCONT", "SIGFPE",  "SIGHUP",   "SIGILL",
    "SIGINT",  "SIGKILL",   "SIGPIPE", "SIGPOLL", "SIGPROF", "SIGQUIT", "SIGSEGV",  "SIGSTOP",
    "SIGSYS",  "SIGTERM",   "SIGTRAP", "SIGTSTP", "SIGTTIN", "SIGTTOU", "SIGURG",   "SIGUSR1",
    "SIGUSR2", "SIGVTALRM", "SIGXCPU", "SIGXFSZ", "SIG_DFL", "SIG_ERR", "SIG_HOLD", "SIG_IGN"};
constexpr std::string_view kLimits[] = {
    "CHAR_BIT", "SCHAR_MIN", "SCHAR_MAX", "UCHAR_MAX", "CHAR_MIN",   "CHAR_MAX", "MB_LEN_MAX",
    "SHRT_MIN", "SHRT_MAX",  "USHRT_MAX", "INT_MIN",   "INT_MAX",    "UINT_MAX", "LONG_MIN",
    "LONG_MAX", "ULONG_MAX", "LLONG_MIN", "LLONG_MAX", "ULLONG_MAX", "PATH_MAX"};
constexpr std::string_view kFloat[] = {
    "FLT_RADIX",        "FLT_ROUNDS",      "FLT_EVAL_METHOD", "DECIMAL_DIG",
    "FLT_MANT_DIG",     "DBL_MANT_DIG",    "LDBL_MANT_DIG",   "FLT_DIG",
    "DBL_DIG",          "LDBL_DIG",        "FLT_MIN_EXP",     "DBL_MIN_EXP",
    "LDBL_MIN_EXP",     "FLT_MIN_10_EXP",  "DBL_MIN_10_EXP",  "LDBL_MIN_10_EXP",
    "FLT_MAX_EXP",      "DBL_MAX_EXP",     "LDBL_MAX_EXP",    "FLT_MAX_10_EXP",
    "DBL_MAX_10_EXP",   "LDBL_MAX_10_EXP", "FLT_MAX",         "DBL_MAX",
    "LDBL_MAX",         "FLT_EPSILON",     "DBL_EPSILON",     "LDBL_EPSILON",
    "FLT_MIN",          "DBL_MIN",         "LDBL_MIN",        "FLT_TRUE_MIN",
    "DBL_TRUE_MIN",     "LDBL_TRUE_MIN",   "FLT_DECIMAL_DIG", "DBL_DECIMAL_DIG",
    "LDBL_DECIMAL_DIG", "FLT_HAS_SUBNORM", "DBL_HAS_SUBNORM", "LDBL_HAS_SUBNORM"};
constexpr std::string_view kMath[] = {"INFINITY",
                                      "NAN",
                                      "HUGE_VAL",
                                      "HUGE_VALF",
                                      "HUGE_VALL",
                                      "FP_INFINITE",
                                      "FP_NAN",
                                      "FP_NORMAL",
                                      "FP_SUBNORMAL",
                                      "FP_ZERO",
                                      "FP_FAST_FMA",
                                      "FP_FAST_FMAF",
                                      "FP_FAST_FMAL",
                                      "FP_ILOGB0",
                                      "FP_ILOGBNAN",
                                      "MATH_ERRNO",
                                      "MATH_ERREXCEPT",
                                      "math_errhandling",
                                      "fpclassify",
                                      "isfinite",
                                      "isinf",
                                      "isnan",
                                      "isnormal",
                                      "signbit",
                                      "isgreater",
                                      "isgreaterequal",
                                      "isless",
                                      "islessequal",
                                      "islessgreater",
                                      "isunordered",
                                      "M_E",
                                      "M_LOG2E",
                                      "M_LOG10E",
                                      "M_LN2",
                                      "M_LN10",
                                      "M_PI",
                                      "M_PI_2",
                                      "M_PI_4",
                                      "M_1_PI",
                                      "M_2_PI",
                                      "M_2_SQRTPI",
                                      "M_SQRT2",
                                      "M_SQRT1_2"};
constexpr std::string_view kFenv[] = {
    "FE_DIVBYZERO", "FE_INEXACT",   "FE_INVALID",    "FE_OVERFLOW", "FE_UNDERFLOW", "FE_ALL_EXCEPT",
    "FE_DOWNWARD",  "FE_TONEAREST", "FE_TOWARDZERO", "FE_UPWARD",   "FE_DFL_ENV"};
constexpr std::string_view kTime[] = {"CLOCKS_PER_SEC",
                                      "TIME_UTC",
                                      "CLOCK_REALTIME",
                                      "CLOCK_MONOTONIC",
                                      "CLOCK_PROCESS_CPUTIME_ID",
                                      "CLOCK_THREAD_CPUTIME_ID",
                                      "TIMER_ABSTIME"};
constexpr std::string_view kLocale[] = {"LC_ALL",      "LC_COLLATE", "LC_CTYPE",
                                        "LC_MONETARY", "LC_NUMERIC", "LC_TIME"};
constexpr std::string_view kSetjmp[] = {"setjmp"};
constexpr std::string_view kStdarg[] = {"va_arg", "va_copy", "va_end", "va_start"};
constexpr std::string_view kWchar[] = {"WEOF", "WCHAR_MIN", "WCHAR_MAX", "WINT_MIN", "WINT_MAX"};
constexpr std::string_view kUnistd[] = {"STDIN_FILENO", "STDOUT_FILENO", "STDERR_FILENO", "F_OK",
                                        "R_OK",         "W_OK",          "X_OK"};
constexpr HeaderMacros kHeaderMacros[] = {
    {"<stddef.h>", kStddef}, {"<stdio.h>", kStdio},   {"<stdlib.h>", kStdlib},
    {"<assert.h>", kAssert}, {"<errno.h>", kErrno},   {"<signal.h>", kSignal},
    {"<limits.h>", kLimits}, {"<float.h>", kFloat},   {"<math.h>", kMath},
    {"<fenv.h>", kFenv},     {"<time.h>", kTime},     {"<locale.h>", kLocale},
    {"<setjmp.h>", kSetjmp}, {"<stdarg.h>", kStdarg}, {"<wchar.h>", kWchar},
    {"<unistd.h>", kUnistd}};

// GCC and clang define these in the GNU modes (-std=gnu++17, the default without -std).
constexpr std::string_view kGnuPredefined[] = {"unix", "linux", "i386"};

// [namespace.std], [namespace.posix]: namespaces a program may not declare.
constexpr std::string_view kReservedNamespaces[] = {"std", "posix"};

bool contains(Words words, std::string_view word) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

// C11 §7.31.10: names that begin with INT or UINT and end with _MAX, _MIN, _WIDTH or _C are
// <stdint.h>'s (INT8_MAX, UINT_LEAST16_MAX, INT64_C, ...).
bool stdint_macro(std::string_view word) {
  if (!word.starts_with("INT") && !word.starts_with("UINT"))
    return false;
  return word.ends_with("_MAX") || word.ends_with("_MIN") || word.ends_with("_WIDTH") ||
         word.ends_with("_C");
}

bool is_word_char(char c) {
  return is_ascii_letter(c) || is_ascii_digit(c);
}

// The identifier from the characters of `name` alone: runs of other characters as one '_',
// no '_' at either end, "s_" before a leading digit, "signal" when nothing is left.
std::string plain_identifier(std::string_view name) {
  std::string out;
  bool pending_separator = false;
  for (const char c : name) {
    // Only ASCII letters and digits are kept: identifiers must compile on every toolchain.
    if (!is_word_char(c)) {
      pending_separator = true;
      continue;
    }
    if (pending_separator && !out.empty())
      out.push_back('_');
    pending_separator = false;
    out.push_back(c);
  }
  if (out.empty())
    return "signal";
  if (is_ascii_digit(out.front()))
    out = "s_" + out;
  return out;
}

// `base` with the suffix number `k`: "x" -> "x_2"; a base that already ends in '_' (a keyword
// such as "class_") takes the number directly, "class_2", so that no "__" appears.
std::string with_suffix(const std::string& base, int k) {
  return base.ends_with('_') ? base + std::to_string(k) : base + "_" + std::to_string(k);
}

}  // namespace

std::optional<std::string> signal_name_problem(std::string_view name) {
  if (const auto bad = first_invalid_utf8(name)) {
    return fmt::format("byte {} (0x{:02x}) is not part of well-formed UTF-8", *bad + 1,
                       static_cast<unsigned char>(name[*bad]));
  }
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto byte = static_cast<unsigned char>(name[i]);
    if (byte < 0x20 || byte == 0x7f)
      return fmt::format("byte {} is the control character 0x{:02x}", i + 1, byte);
  }
  return std::nullopt;
}

std::string printable_name(std::string_view text) {
  std::string out;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t length = utf8_sequence_length(text, at);
    const auto byte = static_cast<unsigned char>(text[at]);
    if (length == 0 || byte < 0x20 || byte == 0x7f) {
      out += fmt::format("\\x{:02x}", byte);
      ++at;
      continue;
    }
    out.append(text.substr(at, length));
    at += length;
  }
  return out;
}

std::optional<std::string> reserved_word_problem(std::string_view word) {
  if (contains(kCppKeywords, word))
    return fmt::format("'{}' is a C++ keyword", word);
  if (contains(kCppAlternativeTokens, word))
    return fmt::format("'{}' is a C++ alternative token (a keyword)", word);
  if (contains(kCOnlyKeywords, word))
    return fmt::format("'{}' is a C keyword", word);
  if (word.starts_with('_'))
    return fmt::format("'{}' is reserved to the implementation (it starts with '_')", word);
  if (word.find("__") != std::string_view::npos)
    return fmt::format("'{}' is reserved to the implementation (it holds '__')", word);
  for (const auto& [header, macros] : kHeaderMacros) {
    if (contains(macros, word))
      return fmt::format("'{}' is a macro of {}", word, header);
  }
  if (stdint_macro(word))
    return fmt::format(
        "'{}' has the form of the <stdint.h> macros (INT or UINT ... _MAX, _MIN, "
        "_WIDTH, _C)",
        word);
  if (contains(kGnuPredefined, word))
    return fmt::format("'{}' is a macro GCC and clang predefine in the GNU modes", word);
  if (contains(kReservedNamespaces, word))
    return fmt::format("'{}' is a namespace reserved by the C++ standard", word);
  return std::nullopt;
}

bool is_c_or_cpp_keyword(std::string_view word) {
  return contains(kCppKeywords, word) || contains(kCppAlternativeTokens, word) ||
         contains(kCOnlyKeywords, word);
}

bool is_plain_identifier(std::string_view word) {
  if (word.empty() || !is_ascii_letter(word.front()) || word.back() == '_')
    return false;
  for (std::size_t i = 0; i < word.size(); ++i) {
    const char c = word[i];
    if (c == '_' ? word[i - 1] == '_' : !is_word_char(c))
      return false;
  }
  return true;
}

std::string to_identifier(std::string_view name) {
  std::string out = plain_identifier(name);
  if (reserved_word_problem(out))
    out.push_back('_');
  return out;
}

SignalIdentifiers to_unique_identifiers(const std::vector<std::string>& names,
                                        std::string_view kind, std::string_view scope_name) {
  // The identifier of each name on its own, and why it is not the name.
  std::vector<std::string> bases;
  std::vector<std::string> reasons;
  for (const auto& name : names) {
    const std::string plain = plain_identifier(name);
    std::string base = to_identifier(name);
    std::string why;
    if (plain != name)
      why =
          "a C identifier holds only ASCII letters, digits and single '_', and starts with a "
          "letter";
    if (const auto reserved = reserved_word_problem(plain)) {
      why += (why.empty() ? "" : "; ") + *reserved;
    } else if (base == scope_name) {
      base.push_back('_');
      why += fmt::format("{}'{}' is the name of the struct that holds it", why.empty() ? "" : "; ",
                         scope_name);
    }
    bases.push_back(std::move(base));
    reasons.push_back(std::move(why));
  }
  // Every base is reserved up front (upper-cased: the C interface's enumerators are), so that a
  // suffix never lands on another name's own identifier; the first name with a base keeps it.
  std::map<std::string, std::size_t> owner;  // upper-cased base -> index of its first name
  for (std::size_t i = 0; i < names.size(); ++i)
    owner.try_emplace(ascii_upper(bases[i]), i);
  SignalIdentifiers out;
  std::set<std::string> used;  // upper-cased
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string key = ascii_upper(bases[i]);
    std::string id = bases[i];
    if (owner.at(key) != i) {
      for (int k = 2; used.contains(ascii_upper(id)) || owner.contains(ascii_upper(id)); ++k)
        id = with_suffix(bases[i], k);
      const std::size_t first = owner.at(key);
      const bool same_case = bases[first] == bases[i];
      reasons[i] += fmt::format(
          "{}{} is the identifier of {} '{}'{}", reasons[i].empty() ? "" : "; ", bases[i], kind,
          names[first], same_case ? "" : " up to case (the C interface upper-cases identifiers)");
    }
    used.insert(ascii_upper(id));
    out.identifiers.push_back(id);
  }
  out.reasons = std::move(reasons);
  return out;
}

}  // namespace rtmor
