// Checks the tangents frontier-ad generates for control_flow.cpp against finite differences and dual
// numbers. Where a branch or an iteration count depends on an active value, each domain keeps to one side.
#include "corpus_harness.hpp"

// The corpus as written (for finite differences) and on dual numbers; see corpus_harness.hpp.
namespace corpus_primal {
#include "control_flow.cpp"
}  // namespace corpus_primal
namespace corpus_dual {
#define double Dual
#include "control_flow.cpp"
#undef double
}  // namespace corpus_dual

#include "control_flow_all.hpp"

namespace {

using corpus::Interval;
using corpus::tangent_agrees;
using namespace corpus_primal;
namespace ad = corpus_ad;
using Domains = std::vector<std::vector<Interval>>;

const std::vector<Interval> kOne = {{-2.0, 2.0}};
const std::vector<Interval> kTwo = {{-2.0, 2.0}, {-2.0, 2.0}};

TEST(CorpusControlFlow, IfElseTakesBothBranches) {
  for (const auto& domain : Domains{{{1.0, 2.0}, {-0.5, 0.5}}, {{-2.0, -1.0}, {-0.5, 0.5}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1, [](const auto* x, auto* y) { y[0] = if_else(x[0], x[1]); },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::if_else::if_else_d(x[0], xd, x[1], xd + nb, yd, nb);
        }));
  }
}

TEST(CorpusControlFlow, IfWithoutElse) {
  for (const auto& domain : Domains{{{0.2, 2.0}}, {{-2.0, -0.2}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1, [](const auto* x, auto* y) { y[0] = if_without_else(x[0]); },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::if_without_else::if_without_else_d(x[0], xd, yd, nb);
        }));
  }
}

TEST(CorpusControlFlow, ElseIfChain) {
  for (const auto& domain : Domains{{{-3.0, -1.2}}, {{-0.8, 0.8}}, {{1.2, 3.0}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1, [](const auto* x, auto* y) { y[0] = else_if_chain(x[0]); },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::else_if_chain::else_if_chain_d(x[0], xd, yd, nb);
        }));
  }
}

TEST(CorpusControlFlow, ForLoopAccumulates) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = for_loop_accumulation(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::for_loop_accumulation::for_loop_accumulation_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusControlFlow, ForLoopWithIntegerBound) {
  for (int n : {1, 4}) {
    EXPECT_TRUE(tangent_agrees(
        kOne, 1, [n](const auto* x, auto* y) { y[0] = for_loop_power(x[0], n); },
        [n](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::for_loop_power::for_loop_power_d(x[0], xd, n, yd, nb);
        }))
        << "n = " << n;
  }
}

TEST(CorpusControlFlow, NestedForLoops) {
  EXPECT_TRUE(tangent_agrees(
      kTwo, 1, [](const auto* x, auto* y) { y[0] = nested_loops(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::nested_loops::nested_loops_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusControlFlow, WhileLoopWithBreak) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = while_loop_with_break(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::while_loop_with_break::while_loop_with_break_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusControlFlow, WhileLoopConditionOnActiveValue) {
  // Four iterations for every x in [1, 1.15]: the fourth crosses 10, the third does not.
  EXPECT_TRUE(tangent_agrees(
      {{1.0, 1.15}}, 1, [](const auto* x, auto* y) { y[0] = while_loop_on_value(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::while_loop_on_value::while_loop_on_value_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusControlFlow, DoWhileLoop) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = do_while_loop(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::do_while_loop::do_while_loop_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusControlFlow, ForLoopWithContinue) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = for_loop_with_continue(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::for_loop_with_continue::for_loop_with_continue_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusControlFlow, ForLoopWithBreakOnActiveValue) {
  // For x in [0.37, 0.48] the sum first exceeds 5 at i = 5 (15 x > 5 > 10 x).
  EXPECT_TRUE(tangent_agrees(
      {{0.37, 0.48}}, 1, [](const auto* x, auto* y) { y[0] = for_loop_with_active_break(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::for_loop_with_active_break::for_loop_with_active_break_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusControlFlow, WhileLoopWithContinue) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = while_loop_with_continue(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::while_loop_with_continue::while_loop_with_continue_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusControlFlow, EarlyReturns) {
  for (const auto& domain : Domains{{{1.2, 2.0}}, {{-2.0, -1.2}}, {{-0.8, 0.8}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1, [](const auto* x, auto* y) { y[0] = early_return(x[0]); },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::early_return::early_return_d(x[0], xd, yd, nb);
        }));
  }
}

TEST(CorpusControlFlow, ReturnInsideLoop) {
  // [1.5, 1.7]: returns at i = 3 (x^16 > 100 > x^8); [0.5, 0.9]: runs to the end.
  for (const auto& domain : Domains{{{1.5, 1.7}}, {{0.5, 0.9}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1, [](const auto* x, auto* y) { y[0] = return_inside_loop(x[0]); },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::return_inside_loop::return_inside_loop_d(x[0], xd, yd, nb);
        }));
  }
}

TEST(CorpusControlFlow, LocalArrayFilledInLoop) {
  EXPECT_TRUE(tangent_agrees(
      kTwo, 1, [](const auto* x, auto* y) { y[0] = local_array_in_loop(x[0], x[1]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::local_array_in_loop::local_array_in_loop_d(x[0], xd, x[1], xd + nb, yd, nb);
      }));
}

TEST(CorpusControlFlow, ConditionalExpressionInLoop) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = conditional_in_loop(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::conditional_in_loop::conditional_in_loop_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusControlFlow, WhileLoopOnPassiveFloatingCounter) {
  constexpr double limit = 3.5;
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = loop_with_passive_bound(x[0], limit); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::loop_with_passive_bound::loop_with_passive_bound_d(x[0], xd, limit, yd, nb);
      }));
}

TEST(CorpusControlFlow, LocalDeclaredInsideLoopBody) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = local_declared_in_loop(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::local_declared_in_loop::local_declared_in_loop_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusControlFlow, ActiveVariableDeclaredInForHeader) {
  // Six iterations everywhere on the domain (t = x, x + 0.5, ..., x + 2.5 < 3).
  EXPECT_TRUE(tangent_agrees(
      {{0.1, 0.4}}, 1, [](const auto* x, auto* y) { y[0] = for_loop_active_variable(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::for_loop_active_variable::for_loop_active_variable_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusControlFlow, ActiveIncrementRunsOnContinue) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = for_loop_active_increment(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::for_loop_active_increment::for_loop_active_increment_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusControlFlow, SwitchTakesEveryCase) {
  for (int mode : {0, 1, 2, 3, 4, -1}) {
    EXPECT_TRUE(tangent_agrees(
        kOne, 1, [mode](const auto* x, auto* y) { y[0] = switch_on_integer(x[0], mode); },
        [mode](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::switch_on_integer::switch_on_integer_d(x[0], xd, mode, yd, nb);
        }))
        << "mode = " << mode;
  }
}

TEST(CorpusControlFlow, SwitchInLoopWithBreakAndContinue) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = switch_in_loop(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::switch_in_loop::switch_in_loop_d(x[0], xd, yd, nb);
      }));
}

TEST(CorpusControlFlow, LoopConditionsThatAssign) {
  // Domains on which both loops run a fixed number of times (3 and 4, then 2 and 4 iterations).
  for (const auto& domain : Domains{{{0.85, 1.15}}, {{1.35, 1.9}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1, [](const auto* x, auto* y) { y[0] = loop_condition_assigns(x[0]); },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::loop_condition_assigns::loop_condition_assigns_d(x[0], xd, yd, nb);
        }));
  }
}

TEST(CorpusControlFlow, ElseIfConditionThatAssigns) {
  // The first branch, the else-if branch (x * x > 1) and neither of them.
  for (const auto& domain : Domains{{{1.6, 2.0}}, {{1.1, 1.4}}, {{-0.9, 0.9}}}) {
    EXPECT_TRUE(tangent_agrees(
        domain, 1, [](const auto* x, auto* y) { y[0] = else_if_condition_assigns(x[0]); },
        [](const double* x, const double* xd, double* y, double* yd, int nb) {
          y[0] = ad::else_if_condition_assigns::else_if_condition_assigns_d(x[0], xd, yd, nb);
        }));
  }
}

TEST(CorpusControlFlow, PassiveCommaIncrementWithATemporary) {
  EXPECT_TRUE(tangent_agrees(
      kOne, 1, [](const auto* x, auto* y) { y[0] = for_header_comma_with_temporary(x[0]); },
      [](const double* x, const double* xd, double* y, double* yd, int nb) {
        y[0] = ad::for_header_comma_with_temporary::for_header_comma_with_temporary_d(x[0], xd, yd, nb);
      }));
}

}  // namespace
