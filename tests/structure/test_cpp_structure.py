"""The size-limit scanner on snippets chosen to mislead a naive brace counter."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cpp_structure as cs  # noqa: E402


def spans(text):
    return [(f.name, f.first_line, f.last_line) for f in cs.functions_in(text)]


class BlankingTest(unittest.TestCase):
    def test_keeps_lines_and_code(self):
        text = 'int a; // {\n/* { \n } */ int b = "{";\n'
        blanked = cs.blank_non_code(text)
        self.assertEqual(len(blanked), len(text))
        self.assertEqual(blanked.count("\n"), text.count("\n"))
        self.assertNotIn("{", blanked)
        self.assertIn("int b =", blanked)

    def test_raw_strings_with_delimiters(self):
        text = 'auto s = R"x(a "quote" )" and { )x"; int f() { return 1; }\n'
        self.assertEqual(spans(text), [("f", 1, 1)])
        text = 'auto s = u8R"(})"; auto t = LR"--(})--";\nint g() {}\n'
        self.assertEqual(spans(text), [("g", 2, 2)])

    def test_escapes_char_literals_and_digit_separators(self):
        text = "char c = '{'; char d = '\\''; const char* s = \"\\\"{\";\n" \
               "int n = 1'000'000 + 0xFF'FF;\nint h() { return '}'; }\n"
        self.assertEqual(spans(text), [("h", 3, 3)])

    def test_preprocessor_lines_and_continuations(self):
        text = "#define OPEN {\n#define MULTI(a) \\\n  { a }\nvoid f() {\n}\n"
        self.assertEqual(spans(text), [("f", 4, 5)])

    def test_line_comment_with_quote(self):
        self.assertEqual(spans("// it's \"{\n void f() {}\n"), [("f", 2, 2)])

    def test_unterminated_constructs_are_errors(self):
        for text in ['/* never closed', 'auto s = "no end\n', 'auto r = R"(no end', "void f() {\n"]:
            with self.assertRaises(cs.ScanError, msg=text):
                cs.functions_in(text)
        with self.assertRaises(cs.ScanError):
            cs.functions_in("}\n")


class FunctionsTest(unittest.TestCase):
    def test_free_and_member_functions_in_namespaces_and_classes(self):
        text = """namespace a {
namespace {
int helper(int x) {
  if (x) { return 1; }
  return 2;
}
}  // namespace
class Foo : public Bar<int> {
 public:
  int get() const { return v_; }
 private:
  struct Inner { void run() {} };
  int v_ = 0;
};
template <class T>
void Foo::set(T t) noexcept {
}
}  // namespace a
"""
        self.assertEqual(spans(text), [("helper", 3, 6), ("get", 10, 10), ("run", 12, 12), ("Foo::set", 15, 17)])

    def test_signature_lines_count_and_comments_before_do_not(self):
        text = "int x;\n// about f\nstd::vector<int>\nf(int a,\n  int b) {\n  return {};\n}\n"
        self.assertEqual(spans(text), [("f", 3, 7)])

    def test_lambdas_and_local_classes_belong_to_their_function(self):
        text = """void outer() {
  auto l = [&](int v) {
    struct Local { int m() { return 1; } };
    return v;
  };
  std::vector<int> v{1, 2};
}
"""
        self.assertEqual(spans(text), [("outer", 1, 7)])

    def test_constructor_with_brace_initialisers(self):
        text = """struct S {
  S(int a) : base_{a}, other_(a), list_{{1, 2}} {
    go();
  }
  Base base_;
};
Thing::Thing() : Base{1, 2} {}
"""
        self.assertEqual(spans(text), [("S", 2, 4), ("Thing::Thing", 7, 7)])

    def test_initialisers_enums_and_tables_are_not_functions(self):
        text = """const int table[] = {1, 2, 3};
enum class Kind { A, B };
static const std::map<int, int> m{{1, 2}};
auto value = compute({1, 2});
struct P { int x; } p = {1};
"""
        self.assertEqual(spans(text), [])

    def test_namespace_scope_lambda_operators_trailing_return_extern_c(self):
        text = """extern "C" {
int c_api(void) { return 0; }
}
auto handler = [](int x) {
  return x;
};
bool Key::operator==(const Key& o) const { return true; }
auto f() -> decltype(a ? b : c) { return a; }
int Foo::operator()(int) { return 0; }
"""
        self.assertEqual(spans(text), [("c_api", 2, 2), ("handler", 4, 6), ("Key::operator==", 7, 7),
                                       ("f", 8, 8), ("Foo::operator()", 9, 9)])

    def test_attributes_and_brackets(self):
        text = "[[nodiscard]] int f(int a[3]) {\n  return a[0];\n}\n"
        self.assertEqual(spans(text), [("f", 1, 3)])


class LimitsTest(unittest.TestCase):
    def write(self, folder, name, text):
        os.makedirs(os.path.join(self.root, folder), exist_ok=True)
        with open(os.path.join(self.root, folder, name), "w") as handle:
            handle.write(text)

    def setUp(self):
        self.temp = tempfile.TemporaryDirectory()
        self.root = self.temp.name

    def tearDown(self):
        self.temp.cleanup()

    def test_limits_are_inclusive_and_both_are_reported(self):
        body = "\n".join("  x();" for _ in range(148))
        self.write("lib", "ok.cpp", "void fits() {\n" + body + "\n}\n")  # 150 lines
        self.write("lib", "long.cpp", "void tooLong() {\n" + body + "\n  y();\n}\n")  # 151 lines
        self.write("lib", "big.h", "int a;\n" * 801)
        self.write("lib", "ok.h", "int a;\n" * 800)
        self.write("lib", "notes.txt", "{\n" * 1000)
        found = [(path, function) for path, _, function, _ in cs.violations(self.root, ["lib"])]
        self.assertEqual(found, [("lib/big.h", None), ("lib/long.cpp", "tooLong")])

    def test_exceptions_must_name_an_issue_and_must_still_be_needed(self):
        body = "\n".join("  x();" for _ in range(160))
        self.write("lib", "long.cpp", "void tooLong() {\n" + body + "\n}\n")
        exceptions = os.path.join(self.root, "exceptions.txt")
        with open(exceptions, "w") as handle:
            handle.write("# comment\nlib/long.cpp tooLong # split in issue 7\n")
        self.assertEqual(cs.check(self.root, ["lib"], exceptions), [])
        with open(exceptions, "a") as handle:
            handle.write("lib/gone.cpp old # issue 7\nlib/long.cpp other\n")
        report = cs.check(self.root, ["lib"], exceptions)
        self.assertEqual(len(report), 2)
        self.assertIn("expected 'path function # owner (issue N)'", report[0])
        self.assertIn("'lib/gone.cpp old' keeps the limits now", report[1])

    def test_unscannable_file_is_a_violation(self):
        self.write("lib", "broken.cpp", "void f() {\n")
        self.assertEqual(len(cs.violations(self.root, ["lib"])), 1)


if __name__ == "__main__":
    unittest.main()
