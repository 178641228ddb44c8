; A small ADL domain exercising every supported feature: type hierarchy, either, constants,
; equality, negative, disjunctive, existential and universal preconditions, imply, conditional
; and universally quantified effects.
(define (domain lights)
  (:requirements :adl)
  (:types lamp switch - device room device - object bulb - lamp)
  (:constants main - switch)
  (:predicates (on ?d - device) (in ?d - device ?r - room) (wired ?s - switch ?l - lamp)
               (broken ?l - lamp) (visited ?r - room) (at ?r - room))
  (:action walk
    :parameters (?from ?to - room)
    :precondition (and (at ?from) (not (= ?from ?to)))
    :effect (and (not (at ?from)) (at ?to) (visited ?to)))
  (:action flip
    :parameters (?s - switch ?r - room)
    :precondition (and (at ?r) (in ?s ?r) (or (= ?s main) (exists (?l - lamp) (wired ?s ?l))))
    :effect (and (when (on ?s) (not (on ?s)))
                 (when (not (on ?s)) (on ?s))
                 (forall (?l - lamp) (when (and (wired ?s ?l) (not (broken ?l)) (not (on ?s))) (on ?l)))
                 (forall (?l - lamp) (when (and (wired ?s ?l) (on ?s)) (not (on ?l))))))
  (:action repair
    :parameters (?l - (either bulb lamp) ?r - room)
    :precondition (and (at ?r) (in ?l ?r) (broken ?l)
                       (forall (?s - switch) (imply (wired ?s ?l) (not (on ?s)))))
    :effect (not (broken ?l))))
