;; Tabletop pick-and-place for a two-armed robot (ABB YuMi), after the action templates of
;; Akbari, Lagriffoul and Rosell, "Combined heuristic task and motion planning for bi-manual robots",
;; section 4.2: Move, MoveHolding, PickUp, PutDown, Stack, UnStack.
;;
;; Configurations are symbols typed by the arm that can reach them (ConfRobLeft, ConfRobRight: the
;; regions Acc_l u Acc_m and Acc_r u Acc_m). Geometry (poses, joint values) is not in the PDDL: it
;; is sampled on demand by the geometric reasoner.
;;
;; Three predicates are never made true by an action; HTAMP adds them to states during search when
;; geometric reasoning or motion planning fails, and grounding must keep them (dynamic predicates):
;;   (iscrit ?o ?q)   movable object ?o blocks the way to configuration ?q (a critical object);
;;                    PutDown and Stack of ?o remove it for every configuration.
;;   (unreach ?r ?q)  arm ?r cannot reach configuration ?q.
;;   (infeas ?p ?o)   object ?o cannot be placed at position ?p.
(define (domain tabletop)
  (:requirements :adl :typing)
  (:types arm obj pos conf - object
          conf-robleft conf-robright - conf)
  (:constants larm rarm - arm)
  (:predicates
    (at ?r - arm ?q - conf)                            ; the arm is at configuration ?q
    (handempty ?r - arm)
    (holding ?r - arm ?o - obj ?q - conf ?p - pos)     ; holding ?o, grasped at ?q, the object at ?p
    (on-surface ?o - obj ?p - pos ?q - conf)           ; ?o on the table at ?p, graspable from ?q
    (on ?o - obj ?under - obj ?p - pos)                ; ?o stacked on ?under
    (clear ?o - obj)
    (in-confrobleft ?q - conf)                         ; ?q was last reached by the left arm
    (in-confrobright ?q - conf)                        ; ?q was last reached by the right arm
    (iscrit ?o - obj ?q - conf)
    (unreach ?r - arm ?q - conf)
    (infeas ?p - pos ?o - obj))

  ;; Move(Rob, Q, Q'): move the empty arm; Q' must be of the arm's configuration type.
  (:action move
    :parameters (?r - arm ?q ?q2 - conf)
    :precondition (and (at ?r ?q) (handempty ?r) (not (unreach ?r ?q2))
                       (forall (?o - obj) (not (iscrit ?o ?q2)))
                       (or (and (= ?r rarm) (exists (?c - conf-robright) (= ?c ?q2)))
                           (and (= ?r larm) (exists (?c - conf-robleft) (= ?c ?q2)))))
    :effect (and (not (at ?r ?q))
                 (when (= ?r rarm) (and (at ?r ?q2) (in-confrobright ?q2)))
                 (when (= ?r larm) (and (at ?r ?q2) (in-confrobleft ?q2)))))

  ;; MoveHolding(Rob, O, Q, Q', Pos, Pos'): carry O from Pos to Pos' if Pos' is feasible for O.
  (:action moveholding
    :parameters (?r - arm ?o - obj ?q ?q2 - conf ?p ?p2 - pos)
    :precondition (and (at ?r ?q) (holding ?r ?o ?q ?p) (not (infeas ?p2 ?o)) (not (unreach ?r ?q2))
                       (forall (?o2 - obj) (not (iscrit ?o2 ?q2)))
                       (or (and (= ?r rarm) (exists (?c - conf-robright) (= ?c ?q2)))
                           (and (= ?r larm) (exists (?c - conf-robleft) (= ?c ?q2)))))
    :effect (and (not (at ?r ?q)) (not (holding ?r ?o ?q ?p)) (holding ?r ?o ?q2 ?p2)
                 (when (= ?r rarm) (and (at ?r ?q2) (in-confrobright ?q2)))
                 (when (= ?r larm) (and (at ?r ?q2) (in-confrobleft ?q2)))))

  ;; PickUp(Rob, O, Q, Pos)
  (:action pickup
    :parameters (?r - arm ?o - obj ?q - conf ?p - pos)
    :precondition (and (at ?r ?q) (handempty ?r) (clear ?o) (on-surface ?o ?p ?q))
    :effect (and (holding ?r ?o ?q ?p) (not (handempty ?r)) (not (on-surface ?o ?p ?q))))

  ;; PutDown(Rob, O, Q, Pos): the object no longer blocks any configuration.
  (:action putdown
    :parameters (?r - arm ?o - obj ?q - conf ?p - pos)
    :precondition (holding ?r ?o ?q ?p)
    :effect (and (handempty ?r) (clear ?o) (on-surface ?o ?p ?q) (not (holding ?r ?o ?q ?p))
                 (forall (?q2 - conf) (not (iscrit ?o ?q2)))))

  ;; Stack(Rob, O, O', Q, Pos)
  (:action stack
    :parameters (?r - arm ?o ?under - obj ?q - conf ?p - pos)
    :precondition (and (clear ?under) (holding ?r ?o ?q ?p) (not (= ?o ?under)))
    :effect (and (handempty ?r) (clear ?o) (on ?o ?under ?p) (not (clear ?under)) (not (holding ?r ?o ?q ?p))
                 (forall (?q2 - conf) (not (iscrit ?o ?q2)))))

  ;; UnStack(Rob, O, O', Q, Pos)
  (:action unstack
    :parameters (?r - arm ?o ?under - obj ?q - conf ?p - pos)
    :precondition (and (at ?r ?q) (handempty ?r) (clear ?o) (on ?o ?under ?p))
    :effect (and (clear ?under) (holding ?r ?o ?q ?p) (not (handempty ?r)) (not (on ?o ?under ?p))
                 (not (clear ?o)))))
