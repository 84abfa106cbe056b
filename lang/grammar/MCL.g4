// MCL 1.1 — the Model Composition Language.
// Shaped for cheap SLL prediction: expressions are layered by precedence instead of one
// left-recursive rule, and every construct is decided by its first one or two tokens except the
// optional condition in front of a rule item.
grammar MCL;

file        : declaration* EOF ;

declaration : attrDecl
            | modelDecl
            | includeDecl
            | startDecl
            | ruleDecl
            ;

// `attr TYPE name;`  `attr TYPE name (min, max[, default]);`  `attr bool name (true);`
// The argument count is checked by the analyser so that a wrong count gets a precise message.
attrDecl    : ATTR attrType ident (LPAREN (expr (COMMA expr)*)? RPAREN)? SEMI ;
attrType    : INT | FLOAT | BOOL ;
modelDecl   : MODEL ident STRING SEMI ;
includeDecl : INCLUDE STRING SEMI ;
startDecl   : START ident SEMI ;
ruleDecl    : ident ARROW (item (COMMA item)*)? SEMI ;

// `cond ? call [* n] [: call [* m]]` or `call [* n]`
item        : expr QUESTION branch (COLON branch)?
            | branch
            ;
branch      : call (STAR quantity=expr)? ;
call        : ident LPAREN (expr (COMMA expr)*)? RPAREN ;

// Both spellings are accepted everywhere a name is declared or called so that the analyser can
// say "rule names start upper case" instead of a bare syntax error.
ident       : NAME | VARIABLE ;

expr        : orExpr ;
orExpr      : andExpr (OR andExpr)* ;
andExpr     : notExpr (AND notExpr)* ;
notExpr     : NOT notExpr
            | comparison
            ;
comparison  : additive (compareOp additive)* ;
compareOp   : LT | LE | GT | GE | EQ | NE ;
additive    : multiplicative (addOp multiplicative)* ;
addOp       : PLUS | MINUS ;
multiplicative : unary (mulOp unary)* ;
mulOp       : STAR | SLASH | PERCENT ;
unary       : MINUS unary
            | primary
            ;
primary     : NUMBER                          # numberLiteral
            | TRUE                            # trueLiteral
            | FALSE                           # falseLiteral
            | PARENT DOT VARIABLE             # parentField
            | NAME DOT VARIABLE               # anchorRef
            | NAME                            # nameRef
            | VARIABLE LPAREN (expr (COMMA expr)*)? RPAREN  # functionCall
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
UNTERMINATED_COMMENT : '/*' .*? EOF ;
UNKNOWN_CHAR         : . ;
