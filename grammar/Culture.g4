// The culture language. grammar/README.md is the reference; compiler/syntax turns the parse tree
// into the AST (only that library sees ANTLR). Rules are written so that the AST builder can walk
// them with explicit accessors: one rule per construct, alternatives labelled where they differ.
grammar Culture;

file_ : declaration* EOF ;

declaration
    : cultureDecl
    | moduleDecl
    | importDecl
    | accountingDecl
    | budgetDecl
    | typeDecl
    | featureDecl
    | motionDecl
    | argumentDecl
    | templateDecl
    | defDecl
    | agentDecl
    | populationDecl
    ;

cultureDecl    : CULTURE IDENT STRING? ;
moduleDecl     : MODULE dottedName ;
importDecl     : IMPORT dottedName ;
dottedName     : IDENT ('.' IDENT)* ;
accountingDecl : ACCOUNTING IDENT ;
budgetDecl     : BUDGET signedInt ;

typeDecl : TYPE IDENT '=' typeExpr ;
typeExpr
    : INT_KW signedInt '..' signedInt                 # intType
    | BOOL                                            # boolType
    | ENUM '{' IDENT (',' IDENT)* ','? '}'            # enumType
    | IDENT                                           # namedType
    ;

featureDecl   : FEATURE IDENT ':' typeExpr featureOption* ;
// `label "..."` and `unit "..." [, "..."]` are contextual words (checked by the AST builder),
// so that `label` and `unit` stay free as feature and argument names.
featureOption
    : COST signedInt                                  # costOption
    | DEFAULT literal                                 # defaultOption
    | IDENT STRING (',' STRING)?                      # textOption
    ;

motionDecl   : MOTION IDENT STRING costSpec? attacksClause* ;
argumentDecl : ARGUMENT IDENT STRING hypothesisSentence? costSpec? (argumentBody | templateUse) ;
// What the speaker says when raising the hypothesis ("I may be older than you."): optional, the
// explanation derives it from the sentence otherwise.
hypothesisSentence : HYPOTHESIS STRING ;
costSpec
    : COST signedInt                                  # uniformCost
    | COST HYPOTHESIS signedInt ',' FACT signedInt    # splitCost
    ;
argumentBody : '{' bodyItem* '}' ;
bodyItem
    : HYPOTHESIS ':' expr                             # hypothesisItem
    | FACT ':' expr                                   # factItem
    | attacksClause                                   # attacksItem
    ;
templateUse   : '=' IDENT '(' callArgs? ')' attacksClause* ;
attacksClause : ATTACKS attackTarget (',' attackTarget)* (EXCEPT IDENT (',' IDENT)*)? ;
attackTarget
    : IDENT '..' IDENT                                # rangeTarget
    | BELOW                                           # belowTarget
    | IDENT                                           # nameTarget
    ;

templateDecl : TEMPLATE IDENT '(' params? ')' '{' templateItem* '}' ;
templateItem
    : HYPOTHESIS ':' expr                             # templateHypothesis
    | FACT ':' expr                                   # templateFact
    ;
defDecl   : DEF IDENT '(' params? ')' '=' expr ;
params    : param (',' param)* ;
param     : IDENT ':' paramType ;
paramType : FEATURE | INT_KW | BOOL | IDENT ;

// `agent city_bus "City bus" budget 10 { ... }`: an optional display name and privacy budget.
agentDecl  : AGENT IDENT STRING? agentBudget? '{' (assignment (',' assignment)* ','?)? '}' ;
agentBudget : BUDGET signedInt ;
assignment : IDENT '=' literal ;

populationDecl : POPULATION '{' populationItem* '}' ;
populationItem
    : IDENT '~' distribution                          # distributionItem
    | REQUIRE expr                                    # requireItem
    ;
distribution
    : UNIFORM literal '..' literal                    # uniformDistribution
    | '{' weight (',' weight)* ','? '}'               # weightedDistribution
    | literal                                         # fixedDistribution
    ;
weight : literal ':' number ;
number : INT | FLOAT ;

literal   : signedInt | TRUE | FALSE | IDENT ;
signedInt : '-'? INT ;

// Expressions: one left-recursive rule, alternatives from the tightest binding to the loosest
// (ANTLR turns it into precedence climbing). One rule instead of one per level keeps the parse
// tree small, which is most of the parsing cost on a 10,000-argument culture.
expr
    : '-' expr                                        # negateExpr
    | expr mulOp expr                                 # mulExpr
    | expr addOp expr                                 # addExpr
    | expr compareOp expr                             # compareExpr
    | expr IN '{' expr (',' expr)* '}'                # inSetExpr
    | expr IN expr '..' expr                          # inRangeExpr
    | NOT expr                                        # notExpr
    | expr AND expr                                   # andExpr
    | expr OR expr                                    # orExpr
    | <assoc=right> expr IMPLIES expr                 # impliesExpr
    | IF expr THEN expr ELSE expr                     # ifExpr
    | INT                                             # intLiteral
    | TRUE                                            # trueLiteral
    | FALSE                                           # falseLiteral
    | SELF '.' IDENT                                  # selfFeature
    | OTHER '.' IDENT                                 # otherFeature
    | IDENT '(' callArgs? ')'                         # call
    | IDENT                                           # name
    | '(' expr ')'                                    # parens
    ;
compareOp : '==' | '!=' | '<' | '<=' | '>' | '>=' ;
addOp     : '+' | '-' ;
mulOp     : '*' | '/' | '%' ;
callArgs : expr (',' expr)* ;

// Keywords (reserved).
CULTURE    : 'culture' ;
MODULE     : 'module' ;
IMPORT     : 'import' ;
ACCOUNTING : 'accounting' ;
BUDGET     : 'budget' ;
TYPE       : 'type' ;
FEATURE    : 'feature' ;
COST       : 'cost' ;
DEFAULT    : 'default' ;
INT_KW     : 'int' ;
BOOL       : 'bool' ;
ENUM       : 'enum' ;
MOTION     : 'motion' ;
ARGUMENT   : 'argument' ;
HYPOTHESIS : 'hypothesis' ;
FACT       : 'fact' ;
ATTACKS    : 'attacks' ;
EXCEPT     : 'except' ;
BELOW      : 'below' ;
TEMPLATE   : 'template' ;
DEF        : 'def' ;
AGENT      : 'agent' ;
POPULATION : 'population' ;
UNIFORM    : 'uniform' ;
REQUIRE    : 'require' ;
IF         : 'if' ;
THEN       : 'then' ;
ELSE       : 'else' ;
IMPLIES    : 'implies' ;
OR         : 'or' ;
AND        : 'and' ;
NOT        : 'not' ;
IN         : 'in' ;
TRUE       : 'true' ;
FALSE      : 'false' ;
SELF       : 'self' ;
OTHER      : 'other' ;

IDENT  : [A-Za-z_] [A-Za-z0-9_]* ;
INT    : [0-9]+ ;
FLOAT  : [0-9]+ '.' [0-9]+ ;
STRING : '"' ( '\\' ~[\r\n] | ~["\\\r\n] )* '"' ;
// A string missing its closing quote: lexed as one token so the builder can say so (E003).
UNTERMINATED_STRING : '"' ( '\\' ~[\r\n] | ~["\\\r\n] )* ;

LINE_COMMENT  : '//' ~[\r\n]* -> skip ;
BLOCK_COMMENT : '/*' .*? '*/' -> skip ;
// An unclosed block comment runs to the end of the file; report it rather than skipping.
UNTERMINATED_COMMENT : '/*' ( ~[*] | '*'+ ~[*/] )* '*'* EOF ;
WS : [ \t\r\n]+ -> skip ;

// Anything else is one bad character; the parser never sees a valid token made of it.
BAD_CHAR : . ;
