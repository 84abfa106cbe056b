// MCL 1.2 — the Model Composition Language.
// Shaped for cheap SLL prediction: expressions are flat (precedence is applied by the AST
// builder), and every decision is made on the next one or two tokens. For that the five 1.1
// rule-body built-ins are keywords: an item starting with one is a call, any other item starts
// with a condition. 1.2's words are contextual, so that no 1.1 file breaks: `enum` is a
// VARIABLE in the attribute-type position (the AST builder checks its spelling), and an item
// `rotate(...)` is read as a condition without '?' whose expression is a call, which the AST
// builder turns into the rotate call (the direct parser decides it on the two tokens `rotate (`).
grammar MCL;

file        : declaration* EOF ;
// The parser front end splits a file into declaration chunks and parses each on its own, so that
// error recovery never runs past the end of one declaration.
chunk       : declaration EOF ;

declaration : attrDecl
            | modelDecl
            | includeDecl
            | startDecl
            | ruleDecl
            ;

// `attr TYPE name;`  `attr TYPE name (min, max[, default]);`  `attr bool name (true);`
// `attr enum name (value, value, ...) [= value];` (1.2)
// The argument count is checked by the analyser so that a wrong count gets a precise message.
attrDecl    : ATTR attrType ident arguments? (ASSIGN assigned=expr)? SEMI ;
attrType    : INT | FLOAT | BOOL | VARIABLE ;   // VARIABLE: `enum` (any other word is reported)
modelDecl   : MODEL ident STRING SEMI ;
includeDecl : INCLUDE STRING SEMI ;
startDecl   : START ident SEMI ;
ruleDecl    : ident parameters? ARROW (item (COMMA item)*)? SEMI ;
// `Doors(model cabin, int doors) -> ...` (1.2). No list at all: a rule without parameters.
parameters  : LPAREN (parameter (COMMA parameter)*)? RPAREN ;
parameter   : paramType=(INT | FLOAT | BOOL | MODEL) ident ;

// `call [* n]` or `cond ? call [* n] [: call [* m]]`. A bare expression item is accepted by the
// grammar so that the AST builder can say what is missing (a '?', or a known built-in).
// Contextual built-ins (1.2: `rotate`, `finish`) are no keywords, so that 1.1 files may keep them as names:
// an item that starts with `rotate (` or `finish (` is the built-in call. Here it is the bare-call form of
// conditionalItem, which the AST builder turns into a call item; the direct parser decides on
// the two tokens.
item        : builtinCall (STAR quantity=expr)?          # callItem
            | expr (QUESTION branch (COLON branch)?)?    # conditionalItem
            ;
branch      : (builtinCall | otherCall) (STAR quantity=expr)? ;
builtinCall : callee=(CONTAINER | SNAP_CONTAINER | RENDER | MIRROR | SHAPE) arguments ;
otherCall   : callee=(NAME | VARIABLE) arguments ;     // unknown function: reported by analysis
// A missing comma between two arguments is accepted here and reported by the AST builder, which
// knows which argument it follows ("expected ',' after the size arguments") and keeps both.
arguments   : LPAREN (expr (COMMA? expr)*)? RPAREN ;

// Both spellings are accepted everywhere a name is declared or called so that the analyser can
// say "rule names start upper case" instead of a bare syntax error.
ident       : NAME | VARIABLE ;

// Expressions are flat: operands separated by binary operators, operators as inline token sets. Precedence (or < and < not <
// comparisons < + - < * / % < unary minus) is applied by the AST builder, which keeps the parse
// tree shallow; a layered or left-recursive expression grammar costs several rule invocations
// and predictions per operand.
expr        : (MINUS | NOT)* primary
              ((OR | AND | LT | LE | GT | GE | EQ | NE | PLUS | MINUS | STAR | SLASH | PERCENT) (MINUS | NOT)* primary)* ;
primary     : NUMBER                          # numberLiteral
            | TRUE                            # trueLiteral
            | FALSE                           # falseLiteral
            | PARENT DOT VARIABLE             # parentField
            | (NAME | VARIABLE) DOT VARIABLE  # anchorRef       // VARIABLE: a model parameter (1.2)
            | (VARIABLE | NAME) arguments      # functionCall    // before nameRef: `Rule(args)` (1.2) is one
            | NAME                            # nameRef         // operand, not a name and a missing comma
            | VARIABLE                        # variableRef
            | LPAREN expr RPAREN              # parenthesized
            ;

ATTR     : 'attr' ;
MODEL    : 'model' ;
START    : 'start' ;
PARENT   : 'parent' ;
INT      : 'int' ;
FLOAT    : 'float' ;
BOOL     : 'bool' ;
TRUE     : 'true' ;
FALSE    : 'false' ;
INCLUDE  : 'include' ;
AND      : 'and' ;
OR       : 'or' ;
NOT      : 'not' ;
TEXTURE  : 'texture' ;   // reserved by the thesis for a later texture resource
CONTAINER      : 'container' ;
SNAP_CONTAINER : 'snap_container' ;
RENDER         : 'render' ;
MIRROR         : 'mirror' ;
SHAPE          : 'shape' ;

ARROW    : '->' ;
SEMI     : ';' ;
COMMA    : ',' ;
LPAREN   : '(' ;
RPAREN   : ')' ;
DOT      : '.' ;
QUESTION : '?' ;
COLON    : ':' ;
STAR     : '*' ;
SLASH    : '/' ;
PERCENT  : '%' ;
PLUS     : '+' ;
MINUS    : '-' ;
LE       : '<=' ;
LT       : '<' ;
GE       : '>=' ;
GT       : '>' ;
EQ       : '==' ;
NE       : '!=' ;
ASSIGN   : '=' ;      // 1.2: an enum attribute's default

NAME     : [A-Z] [A-Za-z0-9_]* ;
VARIABLE : [a-z_] [A-Za-z0-9_]* ;
NUMBER   : [0-9]+ ('.' [0-9]*)? EXPONENT?
         | '.' [0-9]+ EXPONENT?
         ;
fragment EXPONENT : [eE] [+-]? [0-9]+ ;
STRING   : '"' (~["\\\r\n] | '\\' .)* '"' ;

LINE_COMMENT  : '//' ~[\r\n]* -> channel(HIDDEN) ;
BLOCK_COMMENT : '/*' .*? '*/' -> channel(HIDDEN) ;
WS            : [ \t\r\n\f]+ -> channel(HIDDEN) ;

// Error tokens: the lexer never fails; the parser front end turns these into MCL001 messages.
UNTERMINATED_STRING  : '"' (~["\\\r\n] | '\\' .)* ;
// Cannot run past a '*/', so it never beats BLOCK_COMMENT on length.
UNTERMINATED_COMMENT : '/*' ( ~'*' | '*'+ ~[*/] )* '*'* EOF ;
UNKNOWN_CHAR         : . ;
