// `blobtex examples [NAME]`: list the built-in scenes, or print one as YAML.
#include <cstdio>

#include "blobtex/io/examples.h"
#include "commands.h"

namespace blobtex::cli {

void RegisterExamples(CLI::App& app) {
    auto* cmd = app.add_subcommand("examples", "List the built-in scenes, or print one as YAML");
    auto name = std::make_shared<std::string>();
    cmd->add_option("name", *name, "The example to print");
    cmd->callback([name] {
        if (name->empty()) {
            for (const Example& e : Examples())
                std::printf("%-10s %s%s\n", e.name.c_str(), e.description.c_str(),
                            e.name == DefaultExampleName ? " [default]" : "");
            return;
        }
        const Example* e = FindExample(*name);
        if (!e) throw Error("unknown example '" + *name + "'; `blobtex examples` lists them");
        std::fputs(e->yaml.c_str(), stdout);
    });
}

}  // namespace blobtex::cli
