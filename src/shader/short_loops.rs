//! Which loops of a module are short: counted loops whose few iterations
//! are known from the text (`for (float i = 0.0; i < 3.0; ++i)`), with no
//! loop inside them. The driver is asked to unroll these (`driver_spirv`).
//!
//! Why (#42): Mesa unrolls a loop whose trip count it finds only while the
//! body's cost times the count stays under a limit, and the NIR that
//! SPIR-V gives it counts more than the NIR its own GLSL compiler makes
//! from the same source. A loop just over that limit stays rolled on
//! Vulkan and is unrolled on OpenGL: Shadertoy's `corridor_travel` spends
//! 1.6× OpenGL's time in its three-bounce loop for that alone, and the
//! same SPIR-V with the loop marked `Unroll` runs at OpenGL's speed, the
//! same picture bit for bit. The hint is given only where unrolling is
//! cheap: few iterations, no loop inside (after inlining, none in a
//! function it calls), and a bounded body.

use super::statements::any_statement;
use naga::{BinaryOperator, Block, Expression, Function, Handle, Literal, Module, Statement, UnaryOperator};

/// The most iterations of a loop marked to unroll.
const MAX_UNROLLED_TRIPS: u32 = 8;
/// The most expressions the unrolled copies may hold together (the body's
/// and those of the functions it calls, once per call).
const MAX_UNROLLED_EXPRESSIONS: usize = 4096;

/// For every loop of `module`, in the order naga's SPIR-V writer emits them
/// when it writes the whole module (its functions in order, then its entry
/// points; in each, statements in order, an `if`'s accept before its
/// reject, a loop's body before its continuing), whether it is short.
pub fn short_loops(module: &Module) -> Vec<bool> {
    let costs = FunctionCosts::of(module);
    let mut marks = Vec::new();
    let functions = module.functions.iter().map(|(_, function)| function);
    for function in functions.chain(module.entry_points.iter().map(|entry| &entry.function)) {
        walk(&Context { module, function, costs: &costs }, &function.body, &mut marks);
    }
    marks
}

/// What every function costs to inline, and whether it holds a loop.
struct FunctionCosts {
    /// By the function's index in the module's arena.
    expressions: Vec<usize>,
    has_loop: Vec<bool>,
}

impl FunctionCosts {
    fn of(module: &Module) -> Self {
        let mut costs = Self { expressions: Vec::new(), has_loop: Vec::new() };
        // A function calls only functions before it in the arena (naga's validator requires it).
        for (_, function) in module.functions.iter() {
            let (expressions, has_loop) = costs.block_cost(&function.body);
            costs.expressions.push(expressions);
            costs.has_loop.push(has_loop);
        }
        costs
    }

    /// The expressions `block` evaluates (its calls' included) and whether it loops.
    fn block_cost(&self, block: &Block) -> (usize, bool) {
        let mut expressions = 0;
        let mut has_loop = false;
        for statement in block.iter() {
            let mut add = |(count, looping): (usize, bool)| {
                expressions += count;
                has_loop |= looping;
            };
            match statement {
                Statement::Emit(range) => add((range.clone().count(), false)),
                Statement::Block(inner) => add(self.block_cost(inner)),
                Statement::If { accept, reject, .. } => {
                    add(self.block_cost(accept));
                    add(self.block_cost(reject));
                }
                Statement::Switch { cases, .. } => {
                    cases.iter().for_each(|case| add(self.block_cost(&case.body)));
                }
                Statement::Loop { body, continuing, .. } => {
                    add(self.block_cost(body));
                    add(self.block_cost(continuing));
                    has_loop = true;
                }
                Statement::Call { function: callee, .. } => {
                    let index = callee.index();
                    add((
                        1 + self.expressions.get(index).copied().unwrap_or(usize::MAX / 2),
                        self.has_loop.get(index).copied().unwrap_or(true),
                    ));
                }
                _ => add((1, false)),
            }
        }
        (expressions, has_loop)
    }
}

struct Context<'a> {
    module: &'a Module,
    function: &'a Function,
    costs: &'a FunctionCosts,
}

fn walk(context: &Context<'_>, block: &Block, marks: &mut Vec<bool>) {
    for (at, statement) in block.iter().enumerate() {
        match statement {
            Statement::Block(inner) => walk(context, inner, marks),
            Statement::If { accept, reject, .. } => {
                walk(context, accept, marks);
                walk(context, reject, marks);
            }
            Statement::Switch { cases, .. } => cases.iter().for_each(|case| walk(context, &case.body, marks)),
            Statement::Loop { body, continuing, break_if } => {
                let before = &block[..at];
                marks.push(is_short(context, (before, body, continuing), *break_if));
                walk(context, body, marks);
                walk(context, continuing, marks);
            }
            _ => {}
        }
    }
}

fn is_short(
    context: &Context<'_>,
    (before, body, continuing): (&[Statement], &Block, &Block),
    break_if: Option<Handle<Expression>>,
) -> bool {
    if break_if.is_some() {
        return false;
    }
    let Some(trips) = counted_trips((context.module, context.function), (before, body, continuing)) else {
        return false;
    };
    let (body_cost, body_loops) = context.costs.block_cost(body);
    let (continuing_cost, continuing_loops) = context.costs.block_cost(continuing);
    let cost = body_cost.saturating_add(continuing_cost);
    trips <= MAX_UNROLLED_TRIPS
        && !body_loops
        && !continuing_loops
        && (trips as usize).saturating_mul(cost) <= MAX_UNROLLED_EXPRESSIONS
}

/// The counter's value as the loop sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Counter {
    Float(f32),
    Signed(i32),
    Unsigned(u32),
}

/// How many times a counted loop runs its body: a loop whose body opens
/// with `if (counter OP limit) {} else { break; }` (or the negated test
/// breaking), whose continuing block is only `counter = counter ± step`,
/// whose counter is a local variable given a constant just before the loop
/// (or by its initialiser) and neither written nor lent by the body.
fn counted_trips(
    (module, function): (&Module, &Function),
    (before, body, continuing): (&[Statement], &Block, &Block),
) -> Option<u32> {
    let (test, stays) = loop_test(function, body)?;
    let Expression::Binary { op, left, right } = function.expressions[test] else { return None };
    let (counter, limit, op) = match (load_of(function, left), load_of(function, right)) {
        (Some(counter), None) => (counter, constant(module, function, right)?, op),
        (None, Some(counter)) => (counter, constant(module, function, left)?, mirrored(op)?),
        _ => return None,
    };
    let step = step_of((module, function), continuing, counter)?;
    if !body_leaves(function, counter, body) {
        return None;
    }
    let mut value = start_of((module, function), before, counter)?;
    let mut trips = 0;
    while holds(op, value, limit)? == stays {
        trips += 1;
        if trips > MAX_UNROLLED_TRIPS {
            return Some(trips);
        }
        value = stepped(value, step)?;
    }
    Some(trips)
}

/// The loop's test and whether the loop goes on while it holds: the body's
/// first statement that is not an `Emit`, an `if` whose one branch is
/// `break` alone and whose other is empty.
fn loop_test(function: &Function, body: &Block) -> Option<(Handle<Expression>, bool)> {
    let first = body.iter().find(|statement| !matches!(statement, Statement::Emit(_)))?;
    let Statement::If { condition, accept, reject } = first else { return None };
    let is_break = |block: &Block| block.len() == 1 && matches!(block.first(), Some(Statement::Break));
    let (mut condition, mut stays) = match (is_break(accept), is_break(reject)) {
        (false, true) if accept.is_empty() => (*condition, true),
        (true, false) if reject.is_empty() => (*condition, false),
        _ => return None,
    };
    while let Expression::Unary { op: UnaryOperator::LogicalNot, expr } = function.expressions[condition] {
        condition = expr;
        stays = !stays;
    }
    Some((condition, stays))
}

/// Whether `pointer` is the counter's variable itself.
fn is_counter(function: &Function, pointer: Handle<Expression>, counter: Handle<naga::LocalVariable>) -> bool {
    matches!(function.expressions[pointer], Expression::LocalVariable(variable) if variable == counter)
}

/// The local variable `expression` loads, where it is a plain load of one.
fn load_of(function: &Function, expression: Handle<Expression>) -> Option<Handle<naga::LocalVariable>> {
    let Expression::Load { pointer } = function.expressions[expression] else { return None };
    match function.expressions[pointer] {
        Expression::LocalVariable(variable) => Some(variable),
        _ => None,
    }
}

/// `left OP right` written as `right OP' left`.
fn mirrored(op: BinaryOperator) -> Option<BinaryOperator> {
    Some(match op {
        BinaryOperator::Less => BinaryOperator::Greater,
        BinaryOperator::LessEqual => BinaryOperator::GreaterEqual,
        BinaryOperator::Greater => BinaryOperator::Less,
        BinaryOperator::GreaterEqual => BinaryOperator::LessEqual,
        BinaryOperator::Equal | BinaryOperator::NotEqual => op,
        _ => return None,
    })
}

/// A scalar literal, itself or as a named constant's value (`const int N = 3;`).
fn constant(module: &Module, function: &Function, expression: Handle<Expression>) -> Option<Counter> {
    let literal = match function.expressions[expression] {
        Expression::Literal(literal) => literal,
        Expression::Constant(named) => match module.global_expressions[module.constants[named].init] {
            Expression::Literal(literal) => literal,
            _ => return None,
        },
        _ => return None,
    };
    Some(match literal {
        Literal::F32(value) => Counter::Float(value),
        Literal::I32(value) => Counter::Signed(value),
        Literal::U32(value) => Counter::Unsigned(value),
        _ => return None,
    })
}

/// The step of a continuing block that is only `counter = counter ± step`.
fn step_of(
    (module, function): (&Module, &Function),
    continuing: &Block,
    counter: Handle<naga::LocalVariable>,
) -> Option<Counter> {
    let mut stores = continuing.iter().filter(|statement| !matches!(statement, Statement::Emit(_)));
    let Some(Statement::Store { pointer, value }) = stores.next() else { return None };
    if stores.next().is_some() || !is_counter(function, *pointer, counter) {
        return None;
    }
    let Expression::Binary { op, left, right } = function.expressions[*value] else { return None };
    if load_of(function, left) != Some(counter) {
        return None;
    }
    let step = constant(module, function, right)?;
    match op {
        BinaryOperator::Add => Some(step),
        BinaryOperator::Subtract => Some(match step {
            Counter::Float(value) => Counter::Float(-value),
            Counter::Signed(value) => Counter::Signed(value.checked_neg()?),
            Counter::Unsigned(value) => Counter::Unsigned(value.wrapping_neg()),
        }),
        _ => None,
    }
}

/// Whether the body leaves `counter` alone: it neither stores to it nor
/// lends it to a call, at any depth. (The counter is compared as a scalar
/// in the loop's test, so loads, stores and call arguments are the only
/// ways to reach it.)
fn body_leaves(function: &Function, counter: Handle<naga::LocalVariable>, body: &Block) -> bool {
    let pointers: Vec<Handle<Expression>> =
        function.expressions.iter().map(|(handle, _)| handle).filter(|&at| is_counter(function, at, counter)).collect();
    !writes_through(body, &pointers)
}

/// Whether a statement of `block`, at any depth, stores through one of
/// `pointers` or passes one to a call.
fn writes_through(block: &Block, pointers: &[Handle<Expression>]) -> bool {
    any_statement(block, &mut |statement| match statement {
        Statement::Store { pointer, .. } => pointers.contains(pointer),
        Statement::Call { arguments, .. } => arguments.iter().any(|argument| pointers.contains(argument)),
        _ => false,
    })
}

/// The counter's value when the loop starts: the constant of the last
/// statement before the loop, in its block, that stores to it, with no
/// statement between that could change it; or its initialiser where no
/// statement of the block before the loop touches it.
fn start_of(
    (module, function): (&Module, &Function),
    before: &[Statement],
    counter: Handle<naga::LocalVariable>,
) -> Option<Counter> {
    for statement in before.iter().rev() {
        match statement {
            Statement::Store { pointer, value } if is_counter(function, *pointer, counter) => {
                return constant(module, function, *value);
            }
            Statement::Emit(_) | Statement::Store { .. } => {}
            // Control flow, calls and the rest: the counter may have been written inside.
            _ => return None,
        }
    }
    constant(module, function, function.local_variables[counter].init?)
}

fn holds(op: BinaryOperator, value: Counter, limit: Counter) -> Option<bool> {
    use std::cmp::Ordering;
    let ordering = match (value, limit) {
        (Counter::Float(a), Counter::Float(b)) => a.partial_cmp(&b)?,
        (Counter::Signed(a), Counter::Signed(b)) => a.cmp(&b),
        (Counter::Unsigned(a), Counter::Unsigned(b)) => a.cmp(&b),
        _ => return None,
    };
    Some(match op {
        BinaryOperator::Less => ordering == Ordering::Less,
        BinaryOperator::LessEqual => ordering != Ordering::Greater,
        BinaryOperator::Greater => ordering == Ordering::Greater,
        BinaryOperator::GreaterEqual => ordering != Ordering::Less,
        BinaryOperator::Equal => ordering == Ordering::Equal,
        BinaryOperator::NotEqual => ordering != Ordering::Equal,
        _ => return None,
    })
}

/// `value + step` as the GPU computes it (f32, or wrapping 32-bit integers).
fn stepped(value: Counter, step: Counter) -> Option<Counter> {
    Some(match (value, step) {
        (Counter::Float(a), Counter::Float(b)) => Counter::Float(a + b),
        (Counter::Signed(a), Counter::Signed(b)) => Counter::Signed(a.wrapping_add(b)),
        (Counter::Unsigned(a), Counter::Unsigned(b)) => Counter::Unsigned(a.wrapping_add(b)),
        _ => return None,
    })
}
