;; The tabletop domain as the HTAMP planner (src/tamp) grounds it: the action templates of Akbari,
;; Lagriffoul and Rosell, section 4.2 (Move, MoveHolding, PickUp, PutDown), with the iscrit / unreach /
;; infeas predicates that HTAMP adds to states during search (dynamic predicates). Differences from
;; domain.pddl, so that problems with 40 objects ground small:
;;  * static (arm-conf ?r ?q) and (grasp-conf ?r ?q ?o ?p) say which configuration symbols an arm uses and
;;    which configuration grasps which object at which position (the ConfRobLeft / ConfRobRight typing of
;;    the paper, and the position a configuration was sampled for);
;;  * on-surface is (on-surface ?o ?p): the grasp configuration follows from grasp-conf;
;;  * an arm moves from its home configuration (retreat brings it back; putdown ends there, as the
;;    executed plan does: release, back off, return home), so Move grounds linearly in the configurations;
;;  * putdown needs the object to have been moved (picked-from), so it cannot clear isCrit in place;
;;  * no stacking (the clutter problems do not stack).
(define (domain tabletop-htamp)
  (:requirements :adl :typing)
  (:types arm obj pos conf - object)
  (:constants larm rarm - arm home-l home-r - conf)
  (:predicates
    (at ?r - arm ?q - conf)
    (handempty ?r - arm)
    (holding ?r - arm ?o - obj ?q - conf ?p - pos)
    (on-surface ?o - obj ?p - pos)
    (picked-from ?o - obj ?p - pos)
    (arm-conf ?r - arm ?q - conf)
    (grasp-conf ?r - arm ?q - conf ?o - obj ?p - pos)
    (home ?r - arm ?q - conf)
    (iscrit ?o - obj ?q - conf)
    (unreach ?r - arm ?q - conf)
    (infeas ?p - pos ?o - obj))

  (:action move
    :parameters (?r - arm ?h ?q2 - conf)
    :precondition (and (home ?r ?h) (at ?r ?h) (handempty ?r) (arm-conf ?r ?q2) (not (unreach ?r ?q2))
                       (forall (?o - obj) (not (iscrit ?o ?q2))))
    :effect (and (not (at ?r ?h)) (at ?r ?q2)))

  (:action retreat
    :parameters (?r - arm ?q ?h - conf)
    :precondition (and (home ?r ?h) (at ?r ?q) (handempty ?r) (arm-conf ?r ?q))
    :effect (and (not (at ?r ?q)) (at ?r ?h)))

  (:action pickup
    :parameters (?r - arm ?o - obj ?q - conf ?p - pos)
    :precondition (and (at ?r ?q) (handempty ?r) (on-surface ?o ?p) (grasp-conf ?r ?q ?o ?p))
    :effect (and (holding ?r ?o ?q ?p) (picked-from ?o ?p) (not (handempty ?r)) (not (on-surface ?o ?p))))

  (:action moveholding
    :parameters (?r - arm ?o - obj ?q ?q2 - conf ?p ?p2 - pos)
    :precondition (and (at ?r ?q) (holding ?r ?o ?q ?p) (grasp-conf ?r ?q2 ?o ?p2) (not (= ?p ?p2))
                       (not (infeas ?p2 ?o)) (not (unreach ?r ?q2))
                       (forall (?o2 - obj) (not (iscrit ?o2 ?q2))))
    :effect (and (not (at ?r ?q)) (at ?r ?q2) (not (holding ?r ?o ?q ?p)) (holding ?r ?o ?q2 ?p2)))

  (:action putdown
    :parameters (?r - arm ?o - obj ?q ?h - conf ?p - pos)
    :precondition (and (holding ?r ?o ?q ?p) (home ?r ?h) (not (picked-from ?o ?p)))
    :effect (and (handempty ?r) (on-surface ?o ?p) (not (holding ?r ?o ?q ?p)) (not (at ?r ?q)) (at ?r ?h)
                 (forall (?p3 - pos) (not (picked-from ?o ?p3)))
                 (forall (?q3 - conf) (not (iscrit ?o ?q3))))))
