// Reading the expressions of a model file with GiNaC: the checks every
// expression passes (exponents, functions, numbers) and the evaluation of
// constant expressions (parameter values such as -15*pi/180 or 2*r1).
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>

#include "model.hpp"

namespace hybridyn::gen {

// Exponents must be small whole numbers: GiNaC evaluates numeric powers
// exactly, and 9^9^9 would not finish. Also limits the length.
void check_expression_text(const Expr& src);
// Only the functions the generator emits (sin, cos, tan, atan2, atan, asin,
// acos, exp, log, abs, sqrt).
void check_functions(const GiNaC::ex& e, const Expr& src);
// Every number in e finite and real.
void check_numbers(const GiNaC::ex& e, const Expr& src);
// The parser's function table: the supported functions only, so that no other
// function (factorial(10^9)) is even evaluated while reading.
const GiNaC::prototype_table& supported_reader();

// Parses src over `symbols` with supported_reader(). Throws ModelError: for a
// function the generator does not emit, naming it; otherwise "cannot read"
// with GiNaC's reason and `expected` appended.
GiNaC::ex read_expression(const GiNaC::symtab& symbols, const Expr& src, const std::string& expected);

// The value of an expression of numbers, pi and the names in `known`
// (earlier parameters), e.g. "-15*pi/180" or "2*r1". Throws ModelError naming
// the expression and what it may contain; `what` says what the value is for.
double evaluate_constant(const Expr& src, const std::map<std::string, double>& known, const std::string& what);

}  // namespace hybridyn::gen
