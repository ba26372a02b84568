//! A filter's `fs_main` made to mark, as it draws, the tile of each texel
//! it gives colour: the census a pass drawn on live tiles needs of the pass
//! it reads (`graph::live_tiles`), taken where the colour is made instead
//! of by reading the whole texture again after. Before each `return` of
//! the entry point, a colour whose red, green or blue bits are not ±0 stores
//! 1 into `TILE_MARKS_GROUP`'s storage array at its tile's place in a
//! summed-area table `width` entries wide (row and column 0 left empty).

use naga::{
    AddressSpace, ArraySize, BinaryOperator, Binding, Block, BuiltIn, Expression, Function, FunctionArgument,
    GlobalVariable, Handle, Literal, Module, ResourceBinding, ScalarKind, Span, Statement, StorageAccess, Type,
    TypeInner, VectorSize,
};

/// The bind group the marks' storage array is bound at (a filter's are 0–2).
pub const TILE_MARKS_GROUP: u32 = 3;

/// The side of a tile in texels, as the marks and `graph::live_tiles` count them.
pub const TILE_SIDE: u32 = 16;

/// What each `return` of the entry point is preceded by.
struct Marking {
    position: Handle<Expression>,
    marks: Handle<Expression>,
    width: u32,
}

/// Makes `module`'s fragment entry point `entry` mark its coloured texels'
/// tiles in a table `width` entries wide; `false`, with the module as it
/// was, where it cannot: an entry point returning other than a `vec4<f32>`,
/// taking its position inside a struct, or a result naga refuses.
pub fn mark_tiles(module: &mut Module, entry: &str, width: u32) -> bool {
    let mut marked = module.clone();
    if add_marks(&mut marked, entry, width).is_none() {
        return false;
    }
    let valid = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default())
        .validate(&marked)
        .is_ok();
    if valid {
        *module = marked;
    }
    valid
}

fn add_marks(module: &mut Module, entry: &str, width: u32) -> Option<()> {
    let index = module.entry_points.iter().position(|point| point.name == entry)?;
    let result = module.entry_points[index].function.result.as_ref()?;
    let returns_colour = matches!(
        module.types[result.ty].inner,
        TypeInner::Vector { size: VectorSize::Quad, scalar } if scalar.kind == ScalarKind::Float && scalar.width == 4
    );
    if !returns_colour {
        return None;
    }
    let vec4 = module.types.insert(
        Type { name: None, inner: TypeInner::Vector { size: VectorSize::Quad, scalar: naga::Scalar::F32 } },
        Span::UNDEFINED,
    );
    let u32_type =
        module.types.insert(Type { name: None, inner: TypeInner::Scalar(naga::Scalar::U32) }, Span::UNDEFINED);
    let array = module.types.insert(
        Type { name: None, inner: TypeInner::Array { base: u32_type, size: ArraySize::Dynamic, stride: 4 } },
        Span::UNDEFINED,
    );
    let global = module.global_variables.append(
        GlobalVariable {
            name: Some("sl_tile_marks".to_string()),
            space: AddressSpace::Storage { access: StorageAccess::LOAD | StorageAccess::STORE },
            binding: Some(ResourceBinding { group: TILE_MARKS_GROUP, binding: 0 }),
            ty: array,
            init: None,
            memory_decorations: Default::default(),
        },
        Span::UNDEFINED,
    );
    let types = &module.types;
    let function = &mut module.entry_points[index].function;
    let is_position = |binding: &Option<Binding>| matches!(binding, Some(Binding::BuiltIn(BuiltIn::Position { .. })));
    let position = match function.arguments.iter().position(|argument| is_position(&argument.binding)) {
        Some(at) => at,
        // A struct argument may hold the position: a second one would be refused.
        None if function
            .arguments
            .iter()
            .any(|argument| matches!(types[argument.ty].inner, TypeInner::Struct { .. })) =>
        {
            return None;
        }
        None => {
            function.arguments.push(FunctionArgument {
                name: Some("sl_position".to_string()),
                ty: vec4,
                binding: Some(Binding::BuiltIn(BuiltIn::Position { invariant: false })),
            });
            function.arguments.len() - 1
        }
    };
    let position = function.expressions.append(Expression::FunctionArgument(position as u32), Span::UNDEFINED);
    let marks = function.expressions.append(Expression::GlobalVariable(global), Span::UNDEFINED);
    let marking = Marking { position, marks, width };
    let body = std::mem::take(&mut function.body);
    function.body = marked_block(function, &marking, body);
    Some(())
}

/// `block` with each `return` of a value, in it and in the blocks within it, marked.
fn marked_block(function: &mut Function, marking: &Marking, block: Block) -> Block {
    let mut out = Block::with_capacity(block.len());
    for (statement, span) in block.span_into_iter() {
        let statement = match statement {
            Statement::Return { value: Some(colour) } => {
                for (mark, span) in mark_statements(function, marking, colour).span_into_iter() {
                    out.push(mark, span);
                }
                Statement::Return { value: Some(colour) }
            }
            Statement::Block(inner) => Statement::Block(marked_block(function, marking, inner)),
            Statement::If { condition, accept, reject } => Statement::If {
                condition,
                accept: marked_block(function, marking, accept),
                reject: marked_block(function, marking, reject),
            },
            Statement::Switch { selector, cases } => Statement::Switch {
                selector,
                cases: cases
                    .into_iter()
                    .map(|case| naga::SwitchCase { body: marked_block(function, marking, case.body), ..case })
                    .collect(),
            },
            Statement::Loop { body, continuing, break_if } => Statement::Loop {
                body: marked_block(function, marking, body),
                continuing: marked_block(function, marking, continuing),
                break_if,
            },
            other => other,
        };
        out.push(statement, span);
    }
    out
}

/// The statements that mark `colour`'s tile where it has colour.
fn mark_statements(function: &mut Function, marking: &Marking, colour: Handle<Expression>) -> Block {
    let expressions = &mut function.expressions;
    let mut literal = |value: u32| expressions.append(Expression::Literal(Literal::U32(value)), Span::UNDEFINED);
    let (magnitude, zero, tile, one, width) =
        (literal(0x7fff_ffff), literal(0), literal(TILE_SIDE), literal(1), literal(marking.width));
    let first = expressions.len();
    let mut add = |expression: Expression| expressions.append(expression, Span::UNDEFINED);
    let binary = |op, left, right| Expression::Binary { op, left, right };
    let mut coloured = None;
    for channel in 0..3 {
        let value = add(Expression::AccessIndex { base: colour, index: channel });
        let bits = add(Expression::As { expr: value, kind: ScalarKind::Uint, convert: None });
        let without_sign = add(binary(BinaryOperator::And, bits, magnitude));
        let not_zero = add(binary(BinaryOperator::NotEqual, without_sign, zero));
        coloured = Some(match coloured {
            Some(before) => add(binary(BinaryOperator::LogicalOr, before, not_zero)),
            None => not_zero,
        });
    }
    let mut at = [0u32, 1].map(|axis| {
        let coordinate = add(Expression::AccessIndex { base: marking.position, index: axis });
        let texel = add(Expression::As { expr: coordinate, kind: ScalarKind::Uint, convert: Some(4) });
        let tile_of = add(binary(BinaryOperator::Divide, texel, tile));
        add(binary(BinaryOperator::Add, tile_of, one))
    });
    let row = add(binary(BinaryOperator::Multiply, at[1], width));
    at[0] = add(binary(BinaryOperator::Add, row, at[0]));
    let place = add(Expression::Access { base: marking.marks, index: at[0] });
    let emitted = expressions.range_from(first);
    // Stored once a tile: a tile already marked is only read (a CPU
    // rasterizer's scattered stores cost more than its loads).
    let first_check = expressions.len();
    let mark = expressions.append(Expression::Load { pointer: place }, Span::UNDEFINED);
    let unmarked = expressions.append(binary(BinaryOperator::Equal, mark, zero), Span::UNDEFINED);
    let checked = expressions.range_from(first_check);
    let mut store = Block::with_capacity(1);
    store.push(Statement::Store { pointer: place, value: one }, Span::UNDEFINED);
    let mut check = Block::with_capacity(2);
    check.push(Statement::Emit(checked), Span::UNDEFINED);
    check.push(Statement::If { condition: unmarked, accept: store, reject: Block::new() }, Span::UNDEFINED);
    let mut block = Block::with_capacity(2);
    block.push(Statement::Emit(emitted), Span::UNDEFINED);
    if let Some(condition) = coloured {
        block.push(Statement::If { condition, accept: check, reject: Block::new() }, Span::UNDEFINED);
    }
    block
}

#[cfg(test)]
mod tests {
    use super::*;

    fn module(text: &str) -> Module {
        naga::front::wgsl::parse_str(text).expect("parses")
    }

    #[test]
    fn a_filter_returning_a_colour_marks_its_tiles_and_stays_valid() {
        let mut filter = module(
            "@fragment fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
                if uv.x > 0.5 { return vec4<f32>(uv, 0.0, 1.0); }
                return vec4<f32>(0.0);
            }",
        );
        assert!(mark_tiles(&mut filter, "fs_main", 9));
        let entry = &filter.entry_points[0].function;
        assert_eq!(entry.arguments.len(), 2, "the position is added");
        let marks = filter.global_variables.iter().find(|(_, global)| global.name.as_deref() == Some("sl_tile_marks"));
        assert!(marks.is_some_and(|(_, global)| global.binding == Some(ResourceBinding { group: 3, binding: 0 })));
        // Its own position is used where it takes one.
        let mut positioned =
            module("@fragment fn fs_main(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> { return p; }");
        assert!(mark_tiles(&mut positioned, "fs_main", 9));
        assert_eq!(positioned.entry_points[0].function.arguments.len(), 1);
    }

    #[test]
    fn what_it_cannot_mark_is_left_as_it_was() {
        let text = "struct In { @builtin(position) p: vec4<f32>, @location(0) uv: vec2<f32> }
            @fragment fn fs_main(input: In) -> @location(0) vec4<f32> { return input.p; }";
        let mut with_struct = module(text);
        assert!(!mark_tiles(&mut with_struct, "fs_main", 9));
        assert!(with_struct.global_variables.is_empty(), "unchanged");
        let mut scalar = module("@fragment fn fs_main() -> @location(0) f32 { return 1.0; }");
        assert!(!mark_tiles(&mut scalar, "fs_main", 9));
        assert!(!mark_tiles(&mut module("@fragment fn other() {}"), "fs_main", 9));
    }
}
