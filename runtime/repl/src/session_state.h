#pragma once
// Everything a REPL command reads or changes, and the helpers commands share to turn words into
// agents, nodes, arguments and strategies with errors that list the valid choices.

#include "culture/argu/framework.h"
#include "culture/argu/workspace.h"
#include "culture/dialogue/dialogue.h"
#include "culture/explain/transcript.h"
#include "culture/model/culture.h"

#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace culture::repl {

// Thrown by a command to report a usage or input error; the session prints it and goes on.
struct CommandError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The dialogue being stepped through, if any.
struct Game {
    explain::Player pro, opp; // agents, budgets and strategy names for the explanation
    std::unique_ptr<dialogue::Dialogue> dialogue;
    dialogue::DialogueConfig config; // kept so `undo` can replay the same dialogue
    std::size_t shown = 0;           // moves already printed
    explain::Player& player(model::Role r) { return r == model::Role::Pro ? pro : opp; }
    const explain::Player& player(model::Role r) const { return r == model::Role::Pro ? pro : opp; }
};

struct SessionState {
    explicit SessionState(model::Culture c);

    model::Culture culture;
    dialogue::DialogueTables tables;  // refers to `culture`, which never moves (held by pointer)
    const argu::Framework& framework; // the expanded framework: the tables' adjacency lists
    argu::Workspace workspace;
    std::vector<model::Agent> agents; // the culture's agents, then those defined in the session
    std::map<std::string, std::unique_ptr<dialogue::Strategy>, std::less<>> strategies;
    std::optional<Game> game;
    std::size_t errors = 0;
    std::uint64_t draws = 0; // draws without a seed use 1, 2, 3... in order

    // Lookups by name; each throws CommandError naming the valid choices.
    const model::Agent& agent(std::string_view name) const;
    model::ArgumentId argument(std::string_view name) const;
    model::NodeId node(std::string_view name) const;
    std::string nearest_node(std::string_view name) const; // "; did you mean `A.F.pro`?"
    const dialogue::Strategy& strategy(std::string_view name);
    std::int32_t budget(std::string_view text) const; // a non-negative integer or "unlimited"
    // The running dialogue or an error telling how to start one.
    Game& running_game();

    // Adds or replaces an agent of the session.
    void define_agent(model::Agent agent);
};

// A count of the words a command was given, checked against its usage.
void expect_words(const std::vector<std::string>& words, std::size_t min, std::size_t max,
                  std::string_view usage);

} // namespace culture::repl
