// The culture language. grammar/README.md is the reference; compiler/syntax turns the parse tree
// into the AST (only that library sees ANTLR). Rules are written so that the AST builder can walk
// them with explicit accessors: one rule per construct, alternatives labelled where they differ.
grammar Culture;

@parser::members {
// Whether the name at LA(1) may be an expression's operand: an identifier always; a contextual
// keyword unless the token after it could never follow an operand (an identifier other than a
// population item's `age ~`, a literal, `self`, `other`, `not`, `if`, a type word, `below`, `{`,
// `:`, `=`, `~`, `.`). Then the keyword begins the next declaration or item
// (`def lower(`, `attacks Seat`, `fact:`), so an unfinished expression ends before it, as it did
// when every keyword was reserved. No complete expression is read differently.
bool keywordIsOperand() {
    if (_input->LA(1) == IDENT) {
        return true;
    }
    const size_t next = _input->LA(2);
    switch (next) {
    case antlr4::Token::EOF:
        return true;
    case IDENT:
        // `require x == type` followed by the population item `age ~ ...`
        return getVocabulary().getLiteralName(_input->LA(3)) == "'~'";
    case STRING: case INT: case FLOAT: case SELF: case OTHER: case NOT: case IF: case TRUE:
    case FALSE: case INT_KW: case BOOL: case ENUM: case BELOW:
        return false;
    default:
        break;
    }
    const std::string literal = getVocabulary().getLiteralName(next);
    return literal != "'{'" && literal != "':'" && literal != "'='" && literal != "'~'" &&
           literal != "'.'";
}
}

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
    | expectDecl
    ;

cultureDecl    : CULTURE name STRING? ;
moduleDecl     : MODULE dottedName ;
importDecl     : IMPORT dottedName ;
dottedName     : name ('.' name)* ;
accountingDecl : ACCOUNTING name ;
budgetDecl     : BUDGET signedInt ;

typeDecl : TYPE typeName '=' typeExpr ;
typeExpr
    : INT_KW signedInt '..' signedInt                 # intType
    | BOOL                                            # boolType
    | ENUM '{' name (',' name)* ','? '}'              # enumType
    | typeName                                        # namedType
    ;

featureDecl   : FEATURE name ':' typeExpr featureOption* ;
// `label "..."` and `unit "..." [, "..."]` are contextual words (checked by the AST builder),
// so that `label` and `unit` stay free as feature and argument names.
featureOption
    : COST signedInt                                  # costOption
    | DEFAULT literal                                 # defaultOption
    | IDENT STRING (',' STRING)?                      # textOption
    ;

motionDecl   : MOTION name STRING costSpec? attacksClause* ;
argumentDecl : ARGUMENT name STRING hypothesisSentence? costSpec? (argumentBody | templateUse) ;
// What the speaker says when raising the hypothesis ("I may be older than you."): optional, the
// explanation derives it from the sentence otherwise.
hypothesisSentence : HYPOTHESIS STRING ;
// Factored after `cost`, so that a wrong token there is reported where it stands (`cost two`
// said "expected `cost`" when the two forms were alternatives starting with COST).
costSpec : COST (signedInt | HYPOTHESIS signedInt ',' FACT signedInt) ;
argumentBody : '{' bodyItem* '}' ;
bodyItem
    : HYPOTHESIS ':' expr                             # hypothesisItem
    | FACT ':' expr                                   # factItem
    | attacksClause                                   # attacksItem
    ;
templateUse   : '=' name '(' callArgs? ')' attacksClause* ;
attacksClause : ATTACKS attackTarget (',' attackTarget)* (EXCEPT name (',' name)*)? ;
attackTarget
    : name '..' name                                  # rangeTarget
    | BELOW                                           # belowTarget
    | name                                            # nameTarget
    ;

templateDecl : TEMPLATE name '(' params? ')' '{' templateItem* '}' ;
templateItem
    : HYPOTHESIS ':' expr                             # templateHypothesis
    | FACT ':' expr                                   # templateFact
    ;
defDecl   : DEF name '(' params? ')' '=' expr ;
params    : param (',' param)* ;
param     : name ':' paramType ;
paramType : FEATURE | INT_KW | BOOL | typeName ;

// `agent city_bus "City bus" budget 10 { ... }`: an optional display name and privacy budget.
agentDecl  : AGENT name STRING? agentBudget? '{' (assignment (',' assignment)* ','?)? '}' ;
agentBudget : BUDGET signedInt ;
assignment : name '=' literal ;

populationDecl : POPULATION '{' populationItem* '}' ;
populationItem
    : name '~' distribution                           # distributionItem
    | REQUIRE expr                                    # requireItem
    ;
distribution
    : UNIFORM literal '..' literal                    # uniformDistribution
    | '{' weight (',' weight)* ','? '}'               # weightedDistribution
    | literal                                         # fixedDistribution
    ;
weight : literal ':' number ;
number : INT | FLOAT ;

// An expectation (grammar/README.md, "Expectations"): who must win a dispute between two agents,
// under full information (omega) or in a dialogue `under` a strategy, optionally by which
// argument and how the loser ends. `culture test` checks them.
//   expect cadence vs belle: cadence wins by WorseHealth
//   expect cadence vs { age = 70, health = minor } under defensive budget 3: opp wins, conceded
expectDecl    : EXPECT STRING? expectAgent VS expectAgent expectMotion? expectPlay? ':'
                name WINS expectBy? expectEnd? ;
// A sample agent's name, or an agent described inline (features left out take their defaults).
expectAgent   : name                                               # namedAgent
              | '{' (assignment (',' assignment)* ','?)? '}'       # inlineAgent
              ;
expectMotion  : MOTION name ;
// One strategy for both players or the proponent's then the opponent's; budgets likewise
// (an integer or `unlimited`).
expectPlay    : UNDER name name? (BUDGET expectBudget expectBudget?)? ;
expectBudget  : signedInt | name ;
expectBy      : BY name ;
expectEnd     : ',' (CONVINCED | CONCEDED) ;

literal   : signedInt | TRUE | FALSE | name ;
signedInt : '-'? INT ;

// Names. A word that is a keyword only in one position (a declaration's first word, a feature
// option, `uniform`, `require`, ...) is also a name everywhere a name is accepted: `feature cost:
// int 0..9 cost 2` declares a feature `cost`. `name` lists these contextual keywords (one token
// set, so that a missing name is recovered from as a missing token); every other keyword is reserved: the type words (`int`, `bool`, `enum`), `below` (an attack target,
// where a name also goes) and the words of expressions (`if then else`, `not and or implies in`,
// `true false`, `self other`). `feature` is a name everywhere but where a type is named (`p:
// feature` is a parameter kind), so type names are `typeName`. Keep tests/lsp/tmgrammar.py and
// grammar/README.md in step with these lists.
name
    : IDENT | FEATURE | CULTURE | MODULE | IMPORT | ACCOUNTING | BUDGET | TYPE | COST | DEFAULT
    | MOTION | ARGUMENT | HYPOTHESIS | FACT | ATTACKS | EXCEPT | TEMPLATE | DEF | AGENT
    | POPULATION | UNIFORM | REQUIRE | EXPECT | VS | UNDER | WINS | BY | CONVINCED | CONCEDED
    ;
typeName
    : IDENT | CULTURE | MODULE | IMPORT | ACCOUNTING | BUDGET | TYPE | COST | DEFAULT
    | MOTION | ARGUMENT | HYPOTHESIS | FACT | ATTACKS | EXCEPT | TEMPLATE | DEF | AGENT
    | POPULATION | UNIFORM | REQUIRE | EXPECT | VS | UNDER | WINS | BY | CONVINCED | CONCEDED
    ;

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
    | SELF '.' {keywordIsOperand()}? name             # selfFeature
    | OTHER '.' {keywordIsOperand()}? name            # otherFeature
    | name '(' callArgs? ')'                          # call
    | {keywordIsOperand()}? name                      # nameExpr
    | '(' expr ')'                                    # parens
    ;
compareOp : '==' | '!=' | '<' | '<=' | '>' | '>=' ;
addOp     : '+' | '-' ;
mulOp     : '*' | '/' | '%' ;
callArgs : expr (',' expr)* ;

// Keywords: reserved, except those `keywordName` accepts as names (contextual).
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
EXPECT     : 'expect' ;
VS         : 'vs' ;
UNDER      : 'under' ;
WINS       : 'wins' ;
BY         : 'by' ;
CONVINCED  : 'convinced' ;
CONCEDED   : 'conceded' ;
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
