//! The Rayshade 4.0 scene reader (spec/rayshade.md). So far this folder
//! holds its built-in C-style preprocessor, `preprocess`, with private
//! helpers: `pp_lex` (lexing), `pp_reader` (the file stack, reading and
//! writing), `pp_directives`, `pp_define` (macro definitions), `pp_token`
//! (tokens), `pp_macros` (expansion), `pp_expr` (`#if` expressions) and
//! `pp_map` (where output bytes came from).

mod pp_define;
mod pp_directives;
mod pp_expr;
mod pp_lex;
mod pp_macros;
mod pp_map;
mod pp_reader;
mod pp_token;
pub mod preprocess;
