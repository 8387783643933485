#pragma once
// How this process's user names the inputs an error message quotes. The `dtes` program's user typed options
// (--set /tether/diameter_m=-1, --vary PTR=1:2:3, --columns a,b, --max-hours H); the Python module's user passed
// arguments (set={"/tether/diameter_m": -1}, vary={...}, columns=[...], max_hours=H) and never saw those options.
// Every message about such an input names it through this header (entry(), field(), column(), or pick() with both
// wordings side by side where the message is written), so a message cannot be added or changed for one caller and
// forgotten for the other. The command line's wording is the default, and its messages are the ones the CLI always
// printed, byte for byte; the Python module switches its process to its own wording once, at import
// (python/src/module.cpp). A process has one kind of user, so the setting is the process's, as Progress::set_quiet.
#include <cstddef>
#include <string>
#include <string_view>

namespace dtes {
class InputError;
}

namespace dtes::wording {

enum class Caller { command_line, python };
void set_caller(Caller c);  // the Python module, at import, before any work
bool python();              // the process's user is the Python module's

// The command line's words, or the Python module's for the same thing (e.g. "--max-hours H" / "max_hours=H").
std::string pick(std::string_view command_line, std::string_view python_words);

// The inputs given as PTR=VALUE: the options --set, --vary, --sample; the Python arguments set, vary and sample,
// dicts {PTR: VALUE} that python/dtes/__init__.py writes as the same "PTR=VALUE" text.
enum class Input { set, vary, sample };
// The input as a whole: "--vary" | "vary".
std::string name(Input in);
// One entry, as given ("PTR=VALUE"): "--vary /a=1:2:3" | vary["/a"] = "1:2:3". A vary list is named by its key
// alone (vary["/a"]: the user wrote a Python list, not the text it became), and a set value is the JSON text with
// Python's None, True, False for null, true, false.
std::string entry(Input in, std::string_view assignment);
// The entry of one field: "--set /a" | set["/a"].
std::string field(Input in, std::string_view pointer);
// The i-th name of the result columns: "--columns NAME" | columns[I] "NAME".
std::string column(std::size_t i, std::string_view name);
// An error from an option's parser about an entry of a file (a mission's model band /sample/k, an optimization's
// /set/k), which the caller blames on that file's JSON path: the command line's text as it always was; in Python
// the error's own message alone, without the name of an argument the user did not give.
std::string in_file_entry(const InputError& e);

}  // namespace dtes::wording
